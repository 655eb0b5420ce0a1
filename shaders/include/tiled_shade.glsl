// The shading pass of `deferred-tiled`, its second pass (after tiled_coarse.comp): one 16x16
// workgroup per screen tile, one thread per pixel.
//   1. The tile's bounds (tile_cull.glsl): min/max view depth of its covered pixels (background
//      excluded) and the largest |coordinate| of their stored positions.
//   2. Its culling volume: four normalised world-space planes through its pixel edges plus the depth
//      slab (tile_cull.glsl, Gribb-Hartmann), each widened by the conservative pad.
//   3. The candidates are its coarse tile's list (tiled_coarse.comp: the lights that touch the
//      128x128 coarse tile, a superset of those touching any of its fine tiles), or all lights where
//      that list overflowed. They are culled in chunks of 256 (one per thread) into a 256-entry shared
//      list that holds the kept lights themselves (copied once, so the pixels' loop reads shared
//      memory, not the light buffer), the tile's pixels shade with that chunk's list, and the next
//      chunk reuses the list: the list never overflows, so no light is ever dropped, whatever the count.
//      Each pixel walks the list in windows of 32 lights: first, for every light of the window (the
//      same light in every thread), the cheap distance test of light_reach.glsl sets a bit where the
//      light's term can be non-zero at the pixel's point; then it evaluates the formula only for its
//      set bits, lowest first. Both are loops, not an `if` around the formula, on purpose: a SIMD CPU
//      device (lavapipe) runs both sides of an `if` under a lane mask, so an `if` saves nothing, while
//      a loop runs only as long as one of its lanes still needs it. A group of pixels then pays the
//      formula about as often as the lights reaching its pixels, not once per light of the tile, and
//      the test loop reads the same light in every lane (no per-lane gather, which lavapipe pays per
//      lane and which made a per-pixel skip loop cost more than the formula once lights are small).
//   4. Each pixel writes TILED_OUTPUT(g, lit) of its G-buffer texel g and its linear lit value
//      (ambient * albedo + the sum of its tile's lights, the formula of lighting.glsl, unchanged):
//      tiled.comp the encoded frame into the target (viewOutput(), exactly like lighting.frag),
//      tiled_lit.comp the lit value into an RGBA32F image that resolve.frag encodes where the target
//      cannot be a storage image (fw::render::ComputeOutput). Pixels outside the image (sizes not a
//      multiple of 16) take part in the barriers but read and write nothing.
// Define TILED_OUTPUT(g, lit) and declare `outputImage` (set 3, binding 0) before including this file.
#include "deferred_interface.glsl"
#include "tile_cull.glsl"
#include "light_reach.glsl"

const uint kChunk = kTileSize * kTileSize;  // lights tested per chunk: one per thread

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;
/// The coarse tiles' light lists (tiled_coarse.comp).
layout(set = 2, binding = 0, std430) readonly buffer CoarseLists { uint coarse[]; };

shared uint tileLightCount;          // entries of the lists below for the current chunk
shared vec4 tileSpheres[kChunk];     // the kept lights' positionRadius
shared vec4 tileColours[kChunk];     // ... and colorIntensity

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = pixel.x < int(frame.width) && pixel.y < int(frame.height);
  uint thread = gl_LocalInvocationIndex;
  if (thread == 0u) {
    resetTileBounds();
    tileLightCount = 0u;
  }
  barrier();

  GSample g = GSample(vec4(0.0), vec4(0.0), vec4(0.0));
  if (inside) g = GSample(texelFetch(gPosition, pixel, 0), texelFetch(gNormal, pixel, 0), texelFetch(gAlbedo, pixel, 0));
  bool covered = inside && g.position.w != 0.0;
  if (covered) addToTileBounds(grownBounds(emptyBounds(), g.position.xyz));
  barrier();

  vec3 lit = vec3(0.0);
  if (frame.view == kViewComposite && tileHasSurface()) {  // the same in every thread
    vec3 x = g.position.xyz;
    vec3 N = g.normal.xyz;
    vec3 V = normalize(frame.cameraPosition.xyz - x);
    if (covered) lit = ambientTerm(frame.ambient.rgb, g.albedo.rgb);

    uvec2 tile = gl_WorkGroupID.xy * kTileSize;
    TileVolume volume = tileVolume(tile, tile + kTileSize);
    uvec2 coarseTile = gl_WorkGroupID.xy / kCoarseTiles;
    uint coarseIndex = coarseTile.y * coarseGrid().x + coarseTile.x;
    uint listBase = coarseListBase(coarseIndex);
    uint candidates = coarse[coarseIndex];
    bool overflow = candidates > kCoarseCapacity;  // the list kept only its count: test all lights
    if (overflow) candidates = lights.count;

    for (uint base = 0u; base < candidates; base += kChunk) {
      // Cull: thread t tests candidate base + t and copies a kept light into the shared list.
      uint k = base + thread;
      if (k < candidates) {
        uint i = overflow ? k : coarse[listBase + k];
        vec4 sphere = lights.items[i].positionRadius;
        if (sphereTouchesTile(sphere, volume)) {
          uint slot = atomicAdd(tileLightCount, 1u);
          tileSpheres[slot] = sphere;
          tileColours[slot] = lights.items[i].colorIntensity;
        }
      }
      barrier();
      // Shade: every covered pixel of the tile with this chunk's list, window by window (see 3.).
      uint count = tileLightCount;
      for (uint first = 0u; first < count; first += 32u) {
        uint window = min(32u, count - first);
        uint reaching = 0u;  // bit k: light first + k may reach x
        for (uint k = 0u; k < window; ++k) reaching |= (sphereMayReach(tileSpheres[first + k], x) ? 1u : 0u) << k;
        if (!covered) reaching = 0u;
        while (reaching != 0u) {
          uint j = first + uint(findLSB(reaching));
          reaching &= reaching - 1u;
          lit += pointLightContribution(PointLight(tileSpheres[j], tileColours[j]), x, N, V, g.albedo.rgb, g.albedo.a,
                                        g.normal.w);
        }
      }
      barrier();
      if (thread == 0u) tileLightCount = 0u;
      barrier();
    }
  }
  if (inside) imageStore(outputImage, pixel, TILED_OUTPUT(g, lit));
}
