#version 450
// `deferred-clustered`, the first level of the lists: one thread per light (times the dispatch's z
// lanes), run twice. The light's pixel rectangle (light_rect.glsl) bounds the bins (kBinTiles x
// kBinTiles tiles, cluster_cull.glsl) it can light; with push.fill = 0 it counts itself into each of
// them (binCounts); after clustered_allocate.comp gave every bin its range, push.fill = 1 visits the
// same bins and writes its index into their lists (counting each bin down, so the slots are 0 ...
// count - 1 of its range). A bin whose list did not fit is left unwritten: its tiles then test every
// light. No depth or box test here: a bin is only a coarse screen region, and the tiles' pass
// (clustered_bounds.comp) tests each listed light against its own clusters. The z lanes share a
// light's bins, bin b of the rectangle going to lane b mod lanes (ClusteredLighting: up to 64 lanes
// where there are few lights, whose rectangles are large, so that no thread walks hundreds of bins;
// 1 for many lights); each (light, bin) pair is visited by exactly one lane, the same in both runs.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "cluster_cull.glsl"

layout(local_size_x = 64) in;

void main() {
  uint i = linearGroup() * 64u + gl_LocalInvocationIndex;
  if (i >= lights.count || frame.view != kViewComposite) return;
  vec2 lo, hi;  // pixels
  if (!lightPixelRect(lights.items[i].positionRadius, lo, hi)) return;
  uvec2 grid = clusterBinGrid();
  uvec2 first = min(uvec2(lo) / kBinSize, grid - 1u);
  uvec2 span = min(uvec2(hi) / kBinSize, grid - 1u) - first + 1u;
  for (uint b = gl_WorkGroupID.z; b < span.x * span.y; b += gl_NumWorkGroups.z) {
    uint bin = (first.y + b / span.x) * grid.x + first.x + b % span.x;
    if (push.fill == 0u) {
      atomicAdd(binCounts[bin], 1u);
      continue;
    }
    uvec2 range = binRanges[bin];
    if (range.x + range.y > push.capacity) continue;  // did not fit: its tiles test every light
    uint slot = atomicAdd(binCounts[bin], 0xffffffffu) - 1u;  // count down: slots count-1 ... 0
    lists.lightIndices[range.x + slot] = i;
  }
}
