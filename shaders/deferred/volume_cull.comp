#version 450
// `deferred-volumes`, before the proxies are drawn: which lights can light a stored surface at all.
// One 16x16 workgroup per 128x128-pixel coarse tile, as tiled_coarse.comp: the coarse tile's bounds
// over its covered pixels (tile_cull.glsl), then every light tested against its volume with the
// same conservative test; a light that any tile keeps is listed once (its flag, set with an atomic
// exchange, says whether another tile listed it already) and counted in the indirect draw's
// instanceCount. A light that reaches a stored point is kept by that point's coarse tile (the test
// only ever keeps extra lights), so no lit pixel loses a light; a light that reaches no surface
// (hovering over a floor, behind everything, off screen) draws no proxy at all, which saves its
// vertex work, triangle set-up and rasterisation. The lights are listed in no fixed order, which
// only reorders the additive blending (a float sum), like the tiled mode's shared lists.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "tile_cull.glsl"
#include "volume_cull.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;

void main() {
  if (gl_LocalInvocationIndex == 0u) resetTileBounds();
  barrier();
  uvec2 origin = gl_WorkGroupID.xy * kCoarseSize;
  addCoarseTileBounds(gPosition, origin);
  barrier();
  if (!tileHasSurface()) return;  // the same in every thread, after the last barrier

  TileVolume volume = tileVolume(origin, origin + kCoarseSize);
  uint count = min(lights.count, kCullCapacity);
  for (uint i = gl_LocalInvocationIndex; i < count; i += kTileSize * kTileSize) {
    if (lightTouchesTile(i, volume) && atomicExchange(culled.words[kCullCapacity + i], 1u) == 0u) {
      culled.words[atomicAdd(culled.instanceCount, 1u)] = i;
    }
  }
}
