#version 450
// `deferred-clustered`, after clustered_bounds.comp: one thread per light, run twice. The light's
// pixel rectangle (light_rect.glsl) bounds the tiles it can light; in each of them it tests every
// occupied cluster (the tile's slice mask) against its depth range and world box
// (cluster_cull.glsl, sphereTouchesCluster). With push.fill = 0 it counts itself into each cluster
// it touches (clusterCounts); after clustered_allocate.comp gave every cluster its list, push.fill =
// 1 repeats the same tests and writes its index into those lists (counting each cluster down, so
// the slots are 0 ... count - 1 of its range). A list that did not fit is left unwritten: the
// shading pass tests every light for that cluster instead. The dispatch's z spreads a light's tile
// rows over gl_NumWorkGroups.z threads (ClusteredLighting: 8 where there are few lights, whose
// rectangles are large; 1 otherwise); each (light, tile) pair is visited by exactly one of them, the
// same one in both runs.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "cluster_cull.glsl"

layout(local_size_x = 64) in;

void main() {
  uint i = linearGroup() * 64u + gl_LocalInvocationIndex;
  if (i >= lights.count || frame.view != kViewComposite) return;
  vec4 sphere = lights.items[i].positionRadius;
  vec2 lo, hi;  // pixels
  if (!lightPixelRect(sphere, lo, hi)) return;
  vec3 c = sphere.xyz;
  float reach = clusterReach(sphere);
  float zc = -dot(viewRow2(), vec4(c, 1.0));
  uvec2 grid = clusterTileGrid();
  uvec2 first = min(uvec2(lo) / kTileSize, grid - 1u);
  uvec2 last = min(uvec2(hi) / kTileSize, grid - 1u);
  for (uint y = first.y + gl_WorkGroupID.z; y <= last.y; y += gl_NumWorkGroups.z) {
    for (uint x = first.x; x <= last.x; ++x) {
      uint tile = y * grid.x + x;
      uint mask = tileWords[tile * kTileWords];
      while (mask != 0u) {
        uint cluster = tile * kSlices + uint(findLSB(mask));
        mask &= mask - 1u;
        if (!sphereTouchesCluster(c, zc, reach, cluster)) continue;
        if (push.fill == 0u) {
          atomicAdd(clusterCounts[cluster], 1u);
          continue;
        }
        uvec2 range = clusterRanges[cluster];
        if (range.x + range.y > push.capacity) continue;  // did not fit: the shading tests every light
        uint slot = atomicAdd(clusterCounts[cluster], 0xffffffffu) - 1u;  // count down: slots count-1 ... 0
        lists.lightIndices[range.x + slot] = i;
      }
    }
  }
}
