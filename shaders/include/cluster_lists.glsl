// The second level of `deferred-clustered`'s lists (clustered_bounds.comp, after the tile's cluster
// bounds are known): the tile's workgroup tests the lights of its bin's list (clustered_bin.comp: the
// lights whose pixel rectangle meets the bin; every light where that list did not fit) against each
// of its occupied clusters, and writes each cluster's list. Twice over the candidates, one per thread
// and 256 at a time: first counting the hits per slice (shared atomics), then, once the tile has
// taken its total from the light-list buffer with one atomic add and every cluster its offset in it,
// writing the indices. So every cluster's list costs its own tile a test per bin candidate, whatever
// the light's size, and no thread walks clusters light by light. A tile whose lists do not fit (more
// than push.tileLimit entries, or past the capacity) marks every cluster first = capacity + 1: the
// shading then tests every light for them. Include after cluster_cull.glsl, in a 16x16 workgroup.
#ifndef TESTBED_CLUSTER_LISTS_GLSL
#define TESTBED_CLUSTER_LISTS_GLSL

const uint kListThreads = kTileSize * kTileSize;
const uint kNoFit = 0xffffffffu;  // listBase of a tile whose lists did not fit

shared vec4 listLo[kSlices + 1u];  // per slice: its cluster's box lo and, in w, zMin; [kSlices]: their union
shared vec4 listHi[kSlices + 1u];  // ... box hi and zMax
shared uint listCount[kSlices];  // per slice: the hits counted
shared uint listSlot[kSlices];   // per slice: the fill's next slot
shared uint listFirst[kSlices];  // per slice: its list's offset within the tile's entries
shared uint listBase;            // the tile's first entry in lists.lightIndices, kNoFit if none

/// The occupied slices (of `mask`) whose cluster light `sphere` touches (sphereTouchesCluster's test
/// on the shared copies of the bounds), one bit each; first the same test on the union of the
/// tile's clusters (index kSlices), which a light that touches none of them mostly fails.
uint clusterHits(vec4 sphere, uint mask) {
  vec3 c = sphere.xyz;
  float reach = clusterReach(sphere);
  float zc = -dot(viewRow2(), vec4(c, 1.0));
  if (!sphereTouchesCluster(c, zc, reach, listLo[kSlices], listHi[kSlices])) return 0u;
  uint hits = 0u;
  while (mask != 0u) {
    uint k = uint(findLSB(mask));
    mask &= mask - 1u;
    if (sphereTouchesCluster(c, zc, reach, listLo[k], listHi[k])) hits |= 1u << k;
  }
  return hits;
}

/// Counts (fill = false) or writes (fill = true) the tile's candidates into its clusters' lists.
void visitCandidates(uint mask, uvec2 binRange, bool everyLight, uint candidates, bool fill) {
  for (uint k = gl_LocalInvocationIndex; k < candidates; k += kListThreads) {
    uint i = everyLight ? k : lists.lightIndices[binRange.x + k];
    uint hits = clusterHits(lights.items[i].positionRadius, mask);
    while (hits != 0u) {
      uint slice = uint(findLSB(hits));
      hits &= hits - 1u;
      if (fill) {
        lists.lightIndices[listBase + listFirst[slice] + atomicAdd(listSlot[slice], 1u)] = i;
      } else {
        atomicAdd(listCount[slice], 1u);
      }
    }
  }
}

/// Builds the lists of tile `tileXY`'s occupied clusters (`mask`, the same in every thread; listLo
/// and listHi of its slices set and a barrier passed) and writes their ranges.
void buildClusterLists(uvec2 tileXY, uint mask) {
  uint thread = gl_LocalInvocationIndex;
  if (thread == 0u) {  // the union of the occupied clusters' bounds (empty where there is none)
    vec4 lo = vec4(1.0 / 0.0), hi = vec4(-1.0 / 0.0);
    for (uint m = mask; m != 0u; m &= m - 1u) {
      lo = min(lo, listLo[findLSB(m)]);
      hi = max(hi, listHi[findLSB(m)]);
    }
    listLo[kSlices] = lo;
    listHi[kSlices] = hi;
  }
  uint tile = tileXY.y * clusterTileGrid().x + tileXY.x;
  uvec2 bins = tileXY / kBinTiles;
  uvec2 binRange = binRanges[bins.y * clusterBinGrid().x + bins.x];
  bool everyLight = binRange.x + binRange.y > push.capacity;  // the bin's list did not fit
  uint candidates = (mask == 0u || frame.view != kViewComposite) ? 0u : everyLight ? lights.count : binRange.y;
  if (thread < kSlices) {
    listCount[thread] = 0u;
    listSlot[thread] = 0u;
  }
  barrier();
  visitCandidates(mask, binRange, everyLight, candidates, false);
  barrier();
  if (thread == 0u) {
    const uint kSaturated = 1u << 30;
    uint total = 0u;  // saturating: a sum past 2^30 cannot fit anyway
    for (uint s = 0u; s < kSlices; ++s) {
      listFirst[s] = total;
      total = listCount[s] >= kSaturated - total ? kSaturated : total + listCount[s];
    }
    uint binUsed = min(lists.binAllocated, push.capacity);  // the clusters' entries follow the bins'
    bool fits = total <= push.tileLimit && total <= push.capacity - binUsed;
    uint base = 0u;
    if (fits && total != 0u) {
      base = atomicAdd(lists.clusterAllocated, total);
      fits = base <= push.capacity - binUsed - total;
    }
    listBase = fits ? binUsed + base : kNoFit;
  }
  barrier();
  if (thread < kSlices && (mask & (1u << thread)) != 0u) {
    uint first = listBase == kNoFit ? push.capacity + 1u : listBase + listFirst[thread];
    clusterRanges[tile * kSlices + thread] = uvec2(first, listCount[thread]);
  }
  if (listBase != kNoFit) visitCandidates(mask, binRange, everyLight, candidates, true);
}

#endif  // TESTBED_CLUSTER_LISTS_GLSL
