#version 450
// `deferred-clustered`, first pass: one 16x16 workgroup per screen tile, one thread per pixel. Each
// covered pixel finds the slice of its stored point's view depth (cluster_cull.glsl, clusterSlice)
// and adds the point to that cluster's bounds (its world box and depth range, shared atomics on
// order-preserving keys as in tile_cull.glsl); the tile then writes its occupied-slice mask, its
// pixels' slices (so that the shading pass reads the very cluster each pixel was counted in,
// never a recomputed one), every cluster's bounds, and zeroes every cluster's light count for the
// assign pass. Threads beyond the image edge take part in the barriers only.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "cluster_cull.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;

shared uint sliceMask;                      // bit k: slice k holds a covered pixel
shared uint sliceWords[kSliceWords];        // the pixels' slices, as in the tile's words
shared uint clusterKeys[kSlices * 8u];      // per slice: min, max depth bits, lo[3], hi[3] keys

void main() {
  uint thread = gl_LocalInvocationIndex;  // kTileSize^2 = kSlices * 8 threads: one key each
  uint field = thread % 8u;
  clusterKeys[thread] = field == 0u ? floatBitsToUint(1.0 / 0.0) : field == 1u ? 0u : field < 5u ? 0xffffffffu : 0u;
  if (thread < kSliceWords) sliceWords[thread] = 0u;
  if (thread == 0u) sliceMask = 0u;
  barrier();

  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = pixel.x < int(frame.width) && pixel.y < int(frame.height);
  vec4 s = inside ? texelFetch(gPosition, pixel, 0) : vec4(0.0);
  if (inside && s.w != 0.0) {
    float z = clusterDepth(s.xyz);
    uint k = clusterSlice(z);
    atomicOr(sliceMask, 1u << k);
    atomicOr(sliceWords[thread / 4u], (k + 1u) << (8u * (thread % 4u)));
    uint base = k * 8u;
    atomicMin(clusterKeys[base], floatBitsToUint(z));
    atomicMax(clusterKeys[base + 1u], floatBitsToUint(z));
    for (uint a = 0u; a < 3u; ++a) {
      atomicMin(clusterKeys[base + 2u + a], orderedKey(s[a]));
      atomicMax(clusterKeys[base + 5u + a], orderedKey(s[a]));
    }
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
    clusterBounds[2u * cluster] = vec4(lo, uintBitsToFloat(clusterKeys[base]));
    clusterBounds[2u * cluster + 1u] = vec4(hi, uintBitsToFloat(clusterKeys[base + 1u]));
    clusterCounts[cluster] = 0u;
  }
  if (thread == 0u && tile == 0u) lists.allocated = 0u;
}
