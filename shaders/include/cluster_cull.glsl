// The clusters of `deferred-clustered` (fw::render::ClusteredLighting; the design and the proof
// that the cull drops no light: docs/render-modes.md, "deferred-clustered"). A cluster is one 16x16
// screen tile x one of kSlices exponential view-depth slices; its bounds are those of the covered
// stored points that fall in it (their world box and view-depth range), so an empty cluster has none
// and a light between two surfaces of one tile is kept by neither. The lists are built in two levels:
// per bin (kBinTiles x kBinTiles tiles) the lights whose pixel rectangle meets it, light by light
// (clustered_bin.comp, clustered_allocate.comp); then per cluster, by its tile's workgroup testing
// its bin's lights (clustered_bounds.comp, cluster_lists.glsl). Set 2 (binding numbers are
// ClusteredLighting's):
//   0  per tile (row-major), kTileWords words: its occupied-slice mask, then its 256 pixels' slices
//      (one byte each, 4 per word, 0 = background, else slice + 1)
//   1  per cluster (tile * kSlices + slice) two vec4: (box lo, zMin), (box hi, zMax)
//   2  per bin its light count (zeroed before the frame, counted up by the bin pass, down by its fill)
//   3  per bin its list: (first entry, count); first > capacity marks a list that did not fit
//   4  the light lists: the bins' and the clusters' allocation counters, 2 words of padding, then
//      `capacity` light indices (the bins' lists first, the clusters' after them)
//   5  per cluster its list: (first entry, count); first > capacity marks a list that did not fit
// Include after deferred_interface.glsl, in a compute shader.
#ifndef TESTBED_CLUSTER_CULL_GLSL
#define TESTBED_CLUSTER_CULL_GLSL

#include "light_rect.glsl"
#include "tile_cull.glsl"  // kTileSize, orderedKey, viewRow2, TileVolume, sphereTouchesTile

const uint kSlices = 32u;                                     // ClusteredLighting::kSlices
const uint kSliceWords = kTileSize * kTileSize / 4u;          // a tile's pixel slices, 4 per word
const uint kTileWords = 1u + kSliceWords;                     // per tile: its mask, then its slices
const uint kBinTiles = 2u;                                    // ClusteredLighting::kBinTiles
const uint kBinSize = kTileSize * kBinTiles;                  // a bin's side in pixels

layout(std430, set = 2, binding = 0) buffer ClusterTiles { uint tileWords[]; };
layout(std430, set = 2, binding = 1) buffer ClusterBounds { vec4 clusterBounds[]; };
layout(std430, set = 2, binding = 2) buffer BinCounts { uint binCounts[]; };
layout(std430, set = 2, binding = 3) buffer BinRanges { uvec2 binRanges[]; };
layout(std430, set = 2, binding = 4) buffer ClusterLists {
  uint binAllocated;      // entries handed to the bins (each workgroup at most groupLimit: never wraps)
  uint clusterAllocated;  // entries handed to the clusters after the bins' (each tile at most tileLimit)
  uint pad2, pad3;
  uint lightIndices[];
} lists;
layout(std430, set = 2, binding = 5) buffer ClusterRanges { uvec2 clusterRanges[]; };

/// ClusteredLighting::Push: the list capacity (entries of lists.lightIndices); for the bin pass, 0 =
/// count, 1 = fill; for the allocation, the most one workgroup may take; for the cluster lists, the
/// most one tile may take.
layout(push_constant) uniform ClusterPush {
  uint capacity;
  uint fill;
  uint groupLimit;
  uint tileLimit;
} push;

/// Tiles per row and column of the image.
uvec2 clusterTileGrid() { return (uvec2(frame.width, frame.height) + kTileSize - 1u) / kTileSize; }

/// Bins per row and column of the image.
uvec2 clusterBinGrid() { return (uvec2(frame.width, frame.height) + kBinSize - 1u) / kBinSize; }

/// The linear index of this workgroup in a dispatch that may be split over y (ClusteredLighting's
/// dispatchLinear: at most 65535 groups per dimension).
uint linearGroup() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

/// The view depth of a stored point, as the bounds pass measures it (clamped at 0, like tile_cull).
float clusterDepth(vec3 s) { return max(-dot(viewRow2(), vec4(s, 1.0)), 0.0); }

/// The slice of view depth z: exponential between the near and far planes (slice k spans
/// near (far / near)^(k / kSlices) to near (far / near)^((k + 1) / kSlices)), clamped to the range.
/// Only the grouping depends on it: every cluster's bounds are measured from its own points.
uint clusterSlice(float z) {
  float t = log2(max(z, frame.nearPlane) / frame.nearPlane) / log2(frame.farPlane / frame.nearPlane);
  return uint(clamp(floor(t * float(kSlices)), 0.0, float(kSlices - 1u)));
}

/// Light (c, R)'s padded reach for the cluster tests: 1.0001 R (light_reach.glsl: the shading's own
/// cut-off) + 2^-16 (|c| + R + |camera|) for the rounding of the distance and of the view depths.
float clusterReach(vec4 sphere) {
  return 1.0001 * sphere.w + kArithmeticPad * (length(sphere.xyz) + sphere.w + length(frame.cameraPosition.xyz));
}

/// True unless light (c, R), of view depth zc and padded reach `reach`, misses the stored points of a
/// cluster with bounds (lo.xyz, zMin = lo.w), (hi.xyz, zMax = hi.w): beyond its depth range or
/// farther than the reach from its world box.
bool sphereTouchesCluster(vec3 c, float zc, float reach, vec4 lo, vec4 hi) {
  return zc + reach >= lo.w && zc - reach <= hi.w && distanceToBox(c, lo.xyz, hi.xyz) <= reach;
}

/// The full tile_cull.glsl volume of cluster `cluster` of tile `tile` (its planes, box and depths),
/// for the fall-back path of a list that did not fit.
TileVolume clusterVolume(uvec2 tile, uint cluster) {
  vec4 lo = clusterBounds[2u * cluster], hi = clusterBounds[2u * cluster + 1u];
  uvec2 origin = tile * kTileSize;
  return tileVolumeOf(origin, origin + kTileSize, lo.xyz, hi.xyz, lo.w, hi.w);
}

#endif  // TESTBED_CLUSTER_CULL_GLSL
