// The light cull of `deferred-volumes` (set 2): binding 0, for every 16x16-pixel tile of the
// G-buffer, row-major, the world box of its covered pixels' stored positions
// (deferred/volume_tiles.comp writes them each frame); binding 1, per light, whether its sphere can
// reach a stored point (deferred/volume_cull.comp: lightReachesAStoredPoint against those boxes),
// which deferred/light_volume.vert reads to skip the proxy of a light that cannot. Include after
// deferred_interface.glsl; define VOLUME_TILES_ACCESS (e.g. readonly) first to qualify the blocks.
#ifndef VOLUME_TILES_ACCESS
#define VOLUME_TILES_ACCESS
#endif
#include "light_reach.glsl"
#include "light_rect.glsl"

const uint kVolumeTileSize = 16u;  // VolumeLighting::kTileSize

layout(std430, set = 2, binding = 0) VOLUME_TILES_ACCESS buffer VolumeTiles {
  // Two per tile: lo (w = 1 if the tile has a covered pixel, else 0 and the box means nothing), hi.
  vec4 boxes[];
} volumeTiles;

layout(std430, set = 2, binding = 1) VOLUME_TILES_ACCESS buffer VolumeCull {
  uint lightReaches[];  // 1: light i may reach a stored point, 0: it cannot (its proxy draws nothing)
} volumeCull;

/// Tiles per row and column of the image.
uvec2 volumeTileGrid() { return (uvec2(frame.width, frame.height) + kVolumeTileSize - 1u) / kVolumeTileSize; }

/// False only if no stored point lies where the light (c, R) can light it (|s - c| < 1.0001 R, the
/// fragment's own test, light_reach.glsl). For a lit stored point s' of pixel p: its tile's box holds
/// s' exactly (the same values), so the box is nearer to c than 1.0001 R, and the test below
/// (distance to the box <= 1.0001 R + the arithmetic pad) keeps it; that tile is among those tested,
/// since p lies in lightPixelRect (light_rect.glsl, which says why).
bool lightReachesAStoredPoint(vec4 sphere) {
  vec3 c = sphere.xyz;
  float R = sphere.w;
  float reach = 1.0001 * R + kArithmeticPad * (length(c) + R);
  vec2 lo, hi;  // pixels
  if (!lightPixelRect(sphere, lo, hi)) return false;
  uvec2 grid = volumeTileGrid();
  uvec2 first = min(uvec2(lo) / kVolumeTileSize, grid - 1u);
  uvec2 last = min(uvec2(hi) / kVolumeTileSize, grid - 1u);
  for (uint y = first.y; y <= last.y; ++y) {
    for (uint x = first.x; x <= last.x; ++x) {
      uint index = 2u * (y * grid.x + x);
      vec4 boxLo = volumeTiles.boxes[index];
      vec3 boxHi = volumeTiles.boxes[index + 1u].xyz;
      if (boxLo.w != 0.0 && distanceToBox(c, boxLo.xyz, boxHi) <= reach) return true;
    }
  }
  return false;
}
