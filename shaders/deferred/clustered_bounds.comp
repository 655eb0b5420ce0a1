#version 450
// `deferred-clustered`, the tiles' pass (after the bins' lists, clustered_bin.comp): one 16x16
// workgroup per screen tile, one thread per pixel. Each covered pixel finds the slice of its stored
// point's view depth (cluster_cull.glsl, clusterSlice) and its point goes into that cluster's bounds
// (its world box and depth range, shared atomics on order-preserving keys as in tile_cull.glsl). The
// atomics are few: the pixels leave their slice, depth and point in shared memory, then 32 threads
// walk 8 pixels each (half a row) and merge a run of one slice only when the slice changes, so a
// tile pays a few atomics per run, not 8 per pixel (on lavapipe, which serialises shared atomics,
// that made the pass cost more than the shading). The tile then writes its occupied-slice mask, its
// pixels' slices (so that the shading pass reads the very cluster each pixel was counted in, never a
// recomputed one) and every cluster's bounds, and builds its clusters' light lists from its bin's
// (cluster_lists.glsl). Threads beyond the image edge take part in the barriers only.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "cluster_cull.glsl"
#include "cluster_lists.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;

const uint kRun = 8u;                       // pixels per walking thread
const uint kNoSlice = 0xffu;                // a background pixel's slice

shared uint sliceMask;                      // bit k: slice k holds a covered pixel
shared uint sliceWords[kSliceWords];        // the pixels' slices, as in the tile's words
shared uint clusterKeys[kSlices * 8u];      // per slice: min, max depth bits, lo[3], hi[3] keys
shared uint pixelSlice[kTileSize * kTileSize];
shared vec4 pixelPoint[kTileSize * kTileSize];  // xyz = the stored point, w = its view depth

/// Merges one run's bounds into slice k's keys.
void mergeRun(uint k, PartialBounds b) {
  uint base = k * 8u;
  atomicMin(clusterKeys[base], b.minDepthBits);
  atomicMax(clusterKeys[base + 1u], b.maxDepthBits);
  for (uint a = 0u; a < 3u; ++a) {
    atomicMin(clusterKeys[base + 2u + a], b.lo[a]);
    atomicMax(clusterKeys[base + 5u + a], b.hi[a]);
  }
}

void main() {
  uint thread = gl_LocalInvocationIndex;  // kTileSize^2 = kSlices * 8 threads: one key each
  uint field = thread % 8u;
  clusterKeys[thread] = field == 0u ? floatBitsToUint(1.0 / 0.0) : field == 1u ? 0u : field < 5u ? 0xffffffffu : 0u;
  if (thread == 0u) sliceMask = 0u;

  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = pixel.x < int(frame.width) && pixel.y < int(frame.height);
  vec4 s = inside ? texelFetch(gPosition, pixel, 0) : vec4(0.0);
  uint k = kNoSlice;
  if (inside && s.w != 0.0) {
    float z = clusterDepth(s.xyz);
    k = clusterSlice(z);
    pixelPoint[thread] = vec4(s.xyz, z);
  }
  pixelSlice[thread] = k;
  barrier();
  if (thread < kTileSize * kTileSize / kRun) {
    // Runs of one slice along pixels thread * kRun ... + kRun - 1, each merged once; the same thread
    // packs those pixels' slices into their two words and their slices into one mask.
    uint current = kNoSlice, mask = 0u;
    uint words[kRun / 4u] = uint[kRun / 4u](0u, 0u);
    PartialBounds run = emptyBounds();
    for (uint p = thread * kRun; p < thread * kRun + kRun; ++p) {
      uint slice = pixelSlice[p];
      if (slice == kNoSlice) continue;
      mask |= 1u << slice;
      words[(p % kRun) / 4u] |= (slice + 1u) << (8u * (p % 4u));
      if (slice != current) {
        if (current != kNoSlice) mergeRun(current, run);
        current = slice;
        run = emptyBounds();
      }
      vec4 q = pixelPoint[p];
      uvec3 key = uvec3(orderedKey(q.x), orderedKey(q.y), orderedKey(q.z));
      run = PartialBounds(min(run.minDepthBits, floatBitsToUint(q.w)), max(run.maxDepthBits, floatBitsToUint(q.w)),
                          min(run.lo, key), max(run.hi, key));
    }
    if (current != kNoSlice) mergeRun(current, run);
    for (uint j = 0u; j < kRun / 4u; ++j) sliceWords[thread * (kRun / 4u) + j] = words[j];
    if (mask != 0u) atomicOr(sliceMask, mask);
  }
  barrier();
  uint tile = gl_WorkGroupID.y * clusterTileGrid().x + gl_WorkGroupID.x;
  if (thread == 0u) tileWords[tile * kTileWords] = sliceMask;
  if (thread < kSliceWords) tileWords[tile * kTileWords + 1u + thread] = sliceWords[thread];
  if (thread < kSlices) {
    uint cluster = tile * kSlices + thread, base = thread * 8u;
    vec3 lo = vec3(fromOrderedKey(clusterKeys[base + 2u]), fromOrderedKey(clusterKeys[base + 3u]),
                   fromOrderedKey(clusterKeys[base + 4u]));
    vec3 hi = vec3(fromOrderedKey(clusterKeys[base + 5u]), fromOrderedKey(clusterKeys[base + 6u]),
                   fromOrderedKey(clusterKeys[base + 7u]));
    listLo[thread] = vec4(lo, uintBitsToFloat(clusterKeys[base]));
    listHi[thread] = vec4(hi, uintBitsToFloat(clusterKeys[base + 1u]));
    clusterBounds[2u * cluster] = listLo[thread];
    clusterBounds[2u * cluster + 1u] = listHi[thread];
  }
  barrier();
  buildClusterLists(gl_WorkGroupID.xy, sliceMask);
}
