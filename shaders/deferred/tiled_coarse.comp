#version 450
// `deferred-tiled`, first pass: one 16x16 workgroup per 128x128-pixel coarse tile (8x8 fine tiles).
//   1. The coarse tile's bounds (tile_cull.glsl) over all its covered pixels, 64 per thread (each
//      thread reduces its own in registers, then merges them with eight shared atomics).
//   2. Every light tested against the coarse tile's volume (the same padded test as the fine pass);
//      the kept indices go to the tile's list in the coarse buffer: word `index` holds the count,
//      coarseListBase(index) + k the k-th kept light. A count above kCoarseCapacity keeps only the
//      count; the fine pass then reads all lights, so no light is ever dropped.
// The workgroup owns its tile's words, so only a shared counter is needed (no clearing pass).
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "tile_cull.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;
/// Per coarse tile: its light count, then (from coarseListBase) its kept light indices.
layout(set = 2, binding = 0, std430) writeonly buffer CoarseLists { uint coarse[]; };

shared uint listCount;

void main() {
  uint thread = gl_LocalInvocationIndex;
  if (thread == 0u) {
    resetTileBounds();
    listCount = 0u;
  }
  barrier();

  uvec2 origin = gl_WorkGroupID.xy * kCoarseSize;
  addCoarseTileBounds(gPosition, origin);
  barrier();

  uint index = gl_WorkGroupID.y * coarseGrid().x + gl_WorkGroupID.x;
  if (frame.view == kViewComposite && tileHasSurface()) {
    TileVolume volume = tileVolume(origin, origin + kCoarseSize);
    uint base = coarseListBase(index);
    for (uint i = thread; i < lights.count; i += kTileSize * kTileSize) {
      if (lightTouchesTile(i, volume)) {
        uint k = atomicAdd(listCount, 1u);
        if (k < kCoarseCapacity) coarse[base + k] = i;
      }
    }
  }
  barrier();
  if (thread == 0u) coarse[index] = listCount;
}
