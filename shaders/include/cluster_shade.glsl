// The shading pass of `deferred-clustered` (clustered.comp writes the encoded frame into the
// target, clustered_lit.comp the linear lit value for resolve.frag where the target cannot be a
// storage image). One 16x16 workgroup per tile, one thread per pixel. For each occupied cluster of
// the tile (its slice mask), the workgroup reads the cluster's list in chunks of 256 (one light per
// thread) into shared memory, and the pixels of that cluster (the slice the bounds pass stored for
// them) shade with it the way tiled.comp does: per window of 32 lights a bit per light that may reach
// the pixel (light_reach.glsl), then the formula for the set bits only (docs/render-modes.md says
// why loops and not an `if`). A cluster whose list did not fit (cluster_cull.glsl) is shaded from
// every light instead, each tested against the cluster's full volume (tile_cull.glsl). Define
// CLUSTER_OUTPUT(g, lit) (the value stored for G-buffer sample g and linear lit value lit) and
// declare `outputImage` (set 3, binding 0) before including this file.
#include "deferred_interface.glsl"
#include "cluster_cull.glsl"

const uint kChunk = kTileSize * kTileSize;  // lights loaded per chunk: one per thread

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;

shared uint chunkCount;           // entries of the chunk below
shared vec4 chunkSpheres[kChunk];  // the chunk's lights' positionRadius
shared vec4 chunkColours[kChunk];  // ... and colorIntensity

/// Loads chunk `base` of cluster `cluster`'s candidates into shared memory (one per thread): its list
/// entries, or where the list did not fit (`overflow`), lights base ... that touch `volume`.
void loadChunk(uint base, uint candidates, uvec2 range, bool overflow, TileVolume volume) {
  uint thread = gl_LocalInvocationIndex;
  uint k = base + thread;
  if (!overflow) {
    if (thread == 0u) chunkCount = min(kChunk, candidates - base);
    if (k < candidates) {
      uint i = lists.lightIndices[range.x + k];
      chunkSpheres[thread] = lights.items[i].positionRadius;
      chunkColours[thread] = lights.items[i].colorIntensity;
    }
    return;
  }
  if (k < candidates && sphereTouchesTile(lights.items[k].positionRadius, volume)) {
    uint slot = atomicAdd(chunkCount, 1u);
    chunkSpheres[slot] = lights.items[k].positionRadius;
    chunkColours[slot] = lights.items[k].colorIntensity;
  }
}

/// The sum of the loaded chunk's terms at G-buffer sample g (x, N, V its point, normal and view
/// direction), over the lights that may reach x. Only the pixels of the chunk's cluster call it (a
/// SIMD group or warp whose pixels all lie in other slices skips the whole loop).
vec3 shadeChunk(GSample g, vec3 x, vec3 N, vec3 V) {
  vec3 sum = vec3(0.0);
  uint count = chunkCount;
  for (uint first = 0u; first < count; first += 32u) {
    uint window = min(32u, count - first);
    uint reaching = 0u;  // bit k: light first + k may reach x
    for (uint k = 0u; k < window; ++k) reaching |= (sphereMayReach(chunkSpheres[first + k], x) ? 1u : 0u) << k;
    while (reaching != 0u) {
      uint j = first + uint(findLSB(reaching));
      reaching &= reaching - 1u;
      sum += pointLightContribution(PointLight(chunkSpheres[j], chunkColours[j]), x, N, V, g.albedo.rgb, g.albedo.a,
                                    g.normal.w);
    }
  }
  return sum;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = pixel.x < int(frame.width) && pixel.y < int(frame.height);
  uint thread = gl_LocalInvocationIndex;
  if (thread == 0u) chunkCount = 0u;

  GSample g = GSample(vec4(0.0), vec4(0.0), vec4(0.0));
  if (inside) g = GSample(texelFetch(gPosition, pixel, 0), texelFetch(gNormal, pixel, 0), texelFetch(gAlbedo, pixel, 0));
  bool covered = inside && g.position.w != 0.0;
  uvec2 tileXY = gl_WorkGroupID.xy;
  uint tile = tileXY.y * clusterTileGrid().x + tileXY.x;
  uint sliceByte = (tileWords[tile * kTileWords + 1u + thread / 4u] >> (8u * (thread % 4u))) & 0xffu;
  barrier();

  vec3 lit = vec3(0.0);
  if (frame.view == kViewComposite) {  // the same in every thread
    vec3 x = g.position.xyz;
    vec3 N = g.normal.xyz;
    vec3 V = normalize(frame.cameraPosition.xyz - x);
    if (covered) lit = ambientTerm(frame.ambient.rgb, g.albedo.rgb);
    uint mask = tileWords[tile * kTileWords];
    while (mask != 0u) {
      uint slice = uint(findLSB(mask));
      mask &= mask - 1u;
      uint cluster = tile * kSlices + slice;
      uvec2 range = clusterRanges[cluster];
      bool overflow = range.x + range.y > push.capacity;
      uint candidates = overflow ? lights.count : range.y;
      TileVolume volume;
      if (overflow) volume = clusterVolume(tileXY, cluster);
      bool mine = covered && sliceByte == slice + 1u;
      for (uint base = 0u; base < candidates; base += kChunk) {
        loadChunk(base, candidates, range, overflow, volume);
        barrier();
        if (mine) lit += shadeChunk(g, x, N, V);
        barrier();
        if (thread == 0u) chunkCount = 0u;
        barrier();
      }
    }
  }
  if (inside) imageStore(outputImage, pixel, CLUSTER_OUTPUT(g, lit));
}
