// The conservative light-vs-tile test of `deferred-tiled`, shared by its two compute passes
// (deferred/tiled_coarse.comp: 128x128-pixel coarse tiles against all lights; deferred/tiled.comp:
// 16x16 fine tiles against their coarse tile's list). Include after deferred_interface.glsl, in a
// compute shader with a 16x16 workgroup. The math (see deferred_renderer.hpp):
//   - bounds of a tile: min/max view depth zView = -(viewMatrix * s).z of its covered stored points s
//     (background excluded) and their world-space box [lo, hi] (per axis min/max of s), reduced with
//     shared atomics on order-preserving integer keys of the floats (orderedKey);
//   - frustum (Gribb-Hartmann): with M = proj * view and rows r_i, p projects inside the NDC x range
//     [a, b] iff (r_0 - a r_3) . (p, 1) >= 0 and (b r_3 - r_0) . (p, 1) >= 0, the same with r_1 for y;
//     the planes are normalised so that plane . (c, 1) is a signed distance;
//   - light (c, R) kept unless wholly beyond one plane or the slab [zMin, zMax], or farther than R
//     from the box (the distance from c to its nearest box point clamp(c, lo, hi)), each widened by
//     pad = 2^-9 max|s_i| (twice the half-float rounding bound sqrt(3) 2^-11 max|s_i| of a stored
//     point) + 2^-16 (|c| + R) (the test's own float arithmetic).
//     The box test is what keeps the list short when lights are small: a tile of a flat floor has a
//     flat box, so a light hovering higher than R above it is dropped, while its frustum and depth
//     slab (deep on a grazing floor) still hold it. The box holds the stored points exactly (they
//     are the very values the shading reads), so |c - s| < R for a stored s implies a distance < R
//     to the box; the pad only absorbs the rounding of the distance itself (a few ulp, far below it).
// A coarse tile's pixels are a superset of each of its fine tiles', so its bounds contain theirs and
// its pad is at least theirs: every light a fine tile's test keeps, the coarse test keeps too.
#include "light_reach.glsl"  // the pads, distanceToBox

const uint kTileSize = 16u;                  // fine tile side in pixels, = the workgroup side
const uint kCoarseTiles = 8u;                // fine tiles per coarse tile side
const uint kCoarseSize = kTileSize * kCoarseTiles;  // 128 pixels
/// Entries of a coarse tile's list (TiledLighting::kCoarseCapacity must match); a tile with more
/// lights stores only its count, and the fine pass then reads all lights (nothing is ever dropped).
const uint kCoarseCapacity = 8192u;

shared uint tileMinDepthBits;  // floatBitsToUint of the covered pixels' smallest zView
shared uint tileMaxDepthBits;  // ... largest zView
shared uint tileBoxLo[3];      // orderedKey of the smallest stored coordinate, per axis
shared uint tileBoxHi[3];      // ... largest

/// Row 2 of the view matrix: zView(p) = -dot(viewRow2(), (p, 1)).
vec4 viewRow2() { return vec4(frame.viewMatrix[0][2], frame.viewMatrix[1][2], frame.viewMatrix[2][2], frame.viewMatrix[3][2]); }

/// An unsigned key that orders like the float `f` (any sign): negative floats order reversed by
/// their bits, so they are all flipped; non-negative ones get the sign bit set to sort above them.
uint orderedKey(float f) {
  uint b = floatBitsToUint(f);
  return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}
/// The float of an orderedKey (its exact inverse).
float fromOrderedKey(uint k) { return uintBitsToFloat((k & 0x80000000u) != 0u ? k & 0x7fffffffu : ~k); }

/// Empties the tile bounds (one thread, before a barrier).
void resetTileBounds() {
  tileMinDepthBits = floatBitsToUint(1.0 / 0.0);
  tileMaxDepthBits = 0u;
  for (int k = 0; k < 3; ++k) {
    tileBoxLo[k] = 0xffffffffu;
    tileBoxHi[k] = 0u;
  }
}

/// A thread's own part of the tile bounds, as keys (empty: min = +inf bits / all ones, max = 0).
struct PartialBounds {
  uint minDepthBits, maxDepthBits;
  uvec3 lo, hi;  // orderedKey per axis
};

PartialBounds emptyBounds() { return PartialBounds(floatBitsToUint(1.0 / 0.0), 0u, uvec3(0xffffffffu), uvec3(0u)); }

/// `b` grown by the covered stored point `s` (zView clamped at 0 so the bits order like the floats).
PartialBounds grownBounds(PartialBounds b, vec3 s) {
  float zView = max(-dot(viewRow2(), vec4(s, 1.0)), 0.0);
  uvec3 key = uvec3(orderedKey(s.x), orderedKey(s.y), orderedKey(s.z));
  return PartialBounds(min(b.minDepthBits, floatBitsToUint(zView)), max(b.maxDepthBits, floatBitsToUint(zView)),
                       min(b.lo, key), max(b.hi, key));
}

/// Merges a thread's part into the tile bounds (eight shared atomics per thread, not per pixel).
void addToTileBounds(PartialBounds b) {
  atomicMin(tileMinDepthBits, b.minDepthBits);
  atomicMax(tileMaxDepthBits, b.maxDepthBits);
  for (int k = 0; k < 3; ++k) {
    atomicMin(tileBoxLo[k], b.lo[k]);
    atomicMax(tileBoxHi[k], b.hi[k]);
  }
}

/// Adds the covered stored points of the coarse tile whose first pixel is `origin` to the tile
/// bounds (one 16x16 workgroup per coarse tile): each thread reduces its kCoarseTiles^2 pixels, one
/// per fine tile, in registers, then merges them with addToTileBounds.
void addCoarseTileBounds(sampler2D positions, uvec2 origin) {
  PartialBounds bounds = emptyBounds();
  for (uint j = 0u; j < kCoarseTiles; ++j) {
    for (uint i = 0u; i < kCoarseTiles; ++i) {
      uvec2 pixel = origin + gl_LocalInvocationID.xy + uvec2(i, j) * kTileSize;
      if (pixel.x >= frame.width || pixel.y >= frame.height) continue;
      vec4 s = texelFetch(positions, ivec2(pixel), 0);
      if (s.w != 0.0) bounds = grownBounds(bounds, s.xyz);
    }
  }
  addToTileBounds(bounds);
}

/// True if the tile has a covered pixel (after the barrier that follows addToTileBounds).
bool tileHasSurface() { return tileMinDepthBits != floatBitsToUint(1.0 / 0.0); }

/// The normalised plane a . (p, 1) >= 0.
vec4 normalisedPlane(vec4 a) { return a / length(a.xyz); }

/// The culling volume of the pixel rectangle [lo, hi) with the current tile bounds.
struct TileVolume {
  vec4 planes[4];
  vec3 boxLo, boxHi;
  float zMin, zMax, storagePad;
};

/// The culling volume of the pixel rectangle [lo, hi) around stored points of view depths [zMin, zMax]
/// in the world box [boxLo, boxHi].
TileVolume tileVolumeOf(uvec2 lo, uvec2 hi, vec3 boxLo, vec3 boxHi, float zMin, float zMax) {
  // The rectangle's pixel edges in NDC (the viewport maps NDC [-1, 1] to [0, width] and [0, height]).
  vec2 size = vec2(frame.width, frame.height);
  vec2 a = vec2(lo) / size * 2.0 - 1.0;
  vec2 b = vec2(min(hi, uvec2(frame.width, frame.height))) / size * 2.0 - 1.0;
  mat4 rows = transpose(frame.proj * frame.viewMatrix);  // rows[i] = row i of world -> clip
  TileVolume t;
  t.planes = vec4[4](normalisedPlane(rows[0] - a.x * rows[3]), normalisedPlane(b.x * rows[3] - rows[0]),
                     normalisedPlane(rows[1] - a.y * rows[3]), normalisedPlane(b.y * rows[3] - rows[1]));
  t.boxLo = boxLo;
  t.boxHi = boxHi;
  t.zMin = zMin;
  t.zMax = zMax;
  vec3 maxAbs = max(abs(t.boxLo), abs(t.boxHi));  // the largest |coordinate| of a stored point, per axis
  t.storagePad = kStoragePad * max(maxAbs.x, max(maxAbs.y, maxAbs.z));
  return t;
}

/// The culling volume of the pixel rectangle [lo, hi) with the current tile bounds.
TileVolume tileVolume(uvec2 lo, uvec2 hi) {
  return tileVolumeOf(lo, hi, vec3(fromOrderedKey(tileBoxLo[0]), fromOrderedKey(tileBoxLo[1]), fromOrderedKey(tileBoxLo[2])),
                      vec3(fromOrderedKey(tileBoxHi[0]), fromOrderedKey(tileBoxHi[1]), fromOrderedKey(tileBoxHi[2])),
                      uintBitsToFloat(tileMinDepthBits), uintBitsToFloat(tileMaxDepthBits));
}

/// False only if the sphere (c, R) lies wholly outside the tile's volume (so it reaches none of its stored points).
bool sphereTouchesTile(vec4 sphere, TileVolume t) {
  vec3 c = sphere.xyz;
  float R = sphere.w;
  float reach = R + t.storagePad + kArithmeticPad * (length(c) + R);
  float zc = -dot(viewRow2(), vec4(c, 1.0));
  bool touches = zc + reach >= t.zMin && zc - reach <= t.zMax && distanceToBox(c, t.boxLo, t.boxHi) <= reach;
  for (int k = 0; k < 4; ++k) touches = touches && dot(t.planes[k], vec4(c, 1.0)) >= -reach;
  return touches;
}

/// sphereTouchesTile for light `i` of the light buffer.
bool lightTouchesTile(uint i, TileVolume t) { return sphereTouchesTile(lights.items[i].positionRadius, t); }

/// Coarse tiles per row and column of the image.
uvec2 coarseGrid() { return (uvec2(frame.width, frame.height) + kCoarseSize - 1u) / kCoarseSize; }
/// Where coarse tile `index`'s list starts in the coarse buffer (its count is at `index`).
uint coarseListBase(uint index) { return coarseGrid().x * coarseGrid().y + index * kCoarseCapacity; }
