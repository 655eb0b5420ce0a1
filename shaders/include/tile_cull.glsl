// The conservative light-vs-tile test of `deferred-tiled`, shared by its two compute passes
// (deferred/tiled_coarse.comp: 128x128-pixel coarse tiles against all lights; deferred/tiled.comp:
// 16x16 fine tiles against their coarse tile's list). Include after deferred_interface.glsl, in a
// compute shader with a 16x16 workgroup. The math (see deferred_renderer.hpp):
//   - bounds of a tile: min/max view depth zView = -(viewMatrix * s).z of its covered stored points s
//     (background excluded; shared atomics on the float bits: non-negative floats order like their
//     bits) and the largest |coordinate| of s;
//   - frustum (Gribb-Hartmann): with M = proj * view and rows r_i, p projects inside the NDC x range
//     [a, b] iff (r_0 - a r_3) . (p, 1) >= 0 and (b r_3 - r_0) . (p, 1) >= 0, the same with r_1 for y;
//     the planes are normalised so that plane . (c, 1) is a signed distance;
//   - light (c, R) kept unless wholly beyond one plane or the slab [zMin, zMax], each widened by
//     pad = 2^-9 max|s_i| (twice the half-float rounding bound sqrt(3) 2^-11 max|s_i| of a stored
//     point) + 2^-16 (|c| + R) (the test's own float arithmetic).
// A coarse tile's pixels are a superset of each of its fine tiles', so its bounds contain theirs and
// its pad is at least theirs: every light a fine tile's test keeps, the coarse test keeps too.

const uint kTileSize = 16u;                  // fine tile side in pixels, = the workgroup side
const uint kCoarseTiles = 8u;                // fine tiles per coarse tile side
const uint kCoarseSize = kTileSize * kCoarseTiles;  // 128 pixels
/// Entries of a coarse tile's list (TiledLighting::kCoarseCapacity must match); a tile with more
/// lights stores only its count, and the fine pass then reads all lights (nothing is ever dropped).
const uint kCoarseCapacity = 8192u;
const float kStoragePad = 1.0 / 512.0;       // 2^-9: twice the half-float rounding bound
const float kArithmeticPad = 1.0 / 65536.0;

shared uint tileMinDepthBits;  // floatBitsToUint of the covered pixels' smallest zView
shared uint tileMaxDepthBits;  // ... largest zView
shared uint tileMaxAbsBits;    // ... largest |coordinate| of their stored positions

/// Row 2 of the view matrix: zView(p) = -dot(viewRow2(), (p, 1)).
vec4 viewRow2() { return vec4(frame.viewMatrix[0][2], frame.viewMatrix[1][2], frame.viewMatrix[2][2], frame.viewMatrix[3][2]); }

/// Empties the tile bounds (one thread, before a barrier).
void resetTileBounds() {
  tileMinDepthBits = floatBitsToUint(1.0 / 0.0);
  tileMaxDepthBits = 0u;
  tileMaxAbsBits = 0u;
}

/// A thread's own part of the tile bounds, as float bits (empty: min = +inf bits, max = 0).
struct PartialBounds {
  uint minDepthBits, maxDepthBits, maxAbsBits;
};

PartialBounds emptyBounds() { return PartialBounds(floatBitsToUint(1.0 / 0.0), 0u, 0u); }

/// `b` grown by the covered stored point `s` (zView clamped at 0 so the bits order like the floats).
PartialBounds grownBounds(PartialBounds b, vec3 s) {
  float zView = max(-dot(viewRow2(), vec4(s, 1.0)), 0.0);
  vec3 a = abs(s);
  return PartialBounds(min(b.minDepthBits, floatBitsToUint(zView)), max(b.maxDepthBits, floatBitsToUint(zView)),
                       max(b.maxAbsBits, floatBitsToUint(max(a.x, max(a.y, a.z)))));
}

/// Merges a thread's part into the tile bounds (three shared atomics per thread, not per pixel).
void addToTileBounds(PartialBounds b) {
  atomicMin(tileMinDepthBits, b.minDepthBits);
  atomicMax(tileMaxDepthBits, b.maxDepthBits);
  atomicMax(tileMaxAbsBits, b.maxAbsBits);
}

/// True if the tile has a covered pixel (after the barrier that follows addToTileBounds).
bool tileHasSurface() { return tileMinDepthBits != floatBitsToUint(1.0 / 0.0); }

/// The normalised plane a . (p, 1) >= 0.
vec4 normalisedPlane(vec4 a) { return a / length(a.xyz); }

/// The culling volume of the pixel rectangle [lo, hi) with the current tile bounds.
struct TileVolume {
  vec4 planes[4];
  float zMin, zMax, storagePad;
};

TileVolume tileVolume(uvec2 lo, uvec2 hi) {
  // The rectangle's pixel edges in NDC (the viewport maps NDC [-1, 1] to [0, width] and [0, height]).
  vec2 size = vec2(frame.width, frame.height);
  vec2 a = vec2(lo) / size * 2.0 - 1.0;
  vec2 b = vec2(min(hi, uvec2(frame.width, frame.height))) / size * 2.0 - 1.0;
  mat4 rows = transpose(frame.proj * frame.viewMatrix);  // rows[i] = row i of world -> clip
  TileVolume t;
  t.planes = vec4[4](normalisedPlane(rows[0] - a.x * rows[3]), normalisedPlane(b.x * rows[3] - rows[0]),
                     normalisedPlane(rows[1] - a.y * rows[3]), normalisedPlane(b.y * rows[3] - rows[1]));
  t.zMin = uintBitsToFloat(tileMinDepthBits);
  t.zMax = uintBitsToFloat(tileMaxDepthBits);
  t.storagePad = kStoragePad * uintBitsToFloat(tileMaxAbsBits);
  return t;
}

/// False only if light `i` lies wholly outside the tile's volume (so it reaches none of its stored points).
bool lightTouchesTile(uint i, TileVolume t) {
  vec3 c = lights.items[i].positionRadius.xyz;
  float R = lights.items[i].positionRadius.w;
  float reach = R + t.storagePad + kArithmeticPad * (length(c) + R);
  float zc = -dot(viewRow2(), vec4(c, 1.0));
  bool touches = zc + reach >= t.zMin && zc - reach <= t.zMax;
  for (int k = 0; k < 4; ++k) touches = touches && dot(t.planes[k], vec4(c, 1.0)) >= -reach;
  return touches;
}

/// Coarse tiles per row and column of the image.
uvec2 coarseGrid() { return (uvec2(frame.width, frame.height) + kCoarseSize - 1u) / kCoarseSize; }
/// Where coarse tile `index`'s list starts in the coarse buffer (its count is at `index`).
uint coarseListBase(uint index) { return coarseGrid().x * coarseGrid().y + index * kCoarseCapacity; }
