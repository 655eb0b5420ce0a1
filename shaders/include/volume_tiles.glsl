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
/// fragment's own test, light_reach.glsl). The argument, for a lit stored point s' of pixel p:
///   - its tile's box holds s' exactly (the same values), so the box is nearer to c than 1.0001 R,
///     and the test below (distance to the box <= 1.0001 R + the arithmetic pad) keeps it;
///   - that tile is among those tested: p's centre is the projection of the exact surface point s,
///     which lies within rho = 1.0001 R + 2^-9 (max|c_i| + R) of c (s' rounds s to half floats, an
///     error of at most sqrt(3) 2^-11 max|s'_i|, and |s'_i| <= |c_i| + 1.0001 R). Where all eight
///     corners of the box [c - rho, c + rho] are in front of the camera (clip w > 0), the rectangle
///     of their projections holds the projection of that box, hence p's centre; the tested pixels
///     are that rectangle grown by a pixel on every side (the projection's own rounding). Where a
///     corner is not in front of the camera, every tile is tested.
bool lightReachesAStoredPoint(vec4 sphere) {
  vec3 c = sphere.xyz;
  float R = sphere.w;
  vec3 absC = abs(c);
  float rho = 1.0001 * R + kStoragePad * (max(absC.x, max(absC.y, absC.z)) + R);
  float reach = 1.0001 * R + kArithmeticPad * (length(c) + R);

  mat4 m = frame.proj * frame.viewMatrix;
  vec4 centre = m * vec4(c, 1.0);
  vec2 size = vec2(frame.width, frame.height);
  vec2 lo = vec2(0.0), hi = size;  // pixels
  bool inFront = true;
  vec2 ndcLo = vec2(1.0 / 0.0), ndcHi = vec2(-1.0 / 0.0);
  for (int k = 0; k < 8; ++k) {
    vec3 corner = vec3((k & 1) != 0 ? rho : -rho, (k & 2) != 0 ? rho : -rho, (k & 4) != 0 ? rho : -rho);
    vec4 clip = centre + m[0] * corner.x + m[1] * corner.y + m[2] * corner.z;
    inFront = inFront && clip.w > 0.0;
    vec2 ndc = clip.xy / clip.w;
    ndcLo = min(ndcLo, ndc);
    ndcHi = max(ndcHi, ndc);
  }
  // A NaN or overflowing projection (a corner barely in front of the camera, huge coordinates)
  // fails these comparisons too: then every tile is tested.
  bool finite = all(lessThan(abs(ndcLo), vec2(1e30))) && all(lessThan(abs(ndcHi), vec2(1e30)));
  if (inFront && finite) {
    // The viewport maps NDC [-1, 1] to [0, width] and [0, height]; clamped to the image before the
    // conversion to integers below.
    lo = clamp((ndcLo * 0.5 + 0.5) * size - 1.0, vec2(0.0), size);
    hi = clamp((ndcHi * 0.5 + 0.5) * size + 1.0, vec2(0.0), size);
    if (any(greaterThanEqual(lo, hi))) return false;  // wholly off screen
  }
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
