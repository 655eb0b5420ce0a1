#version 450
// `deferred-tiled` lighting (compute): one 16x16 workgroup per screen tile, one thread per pixel.
//   1. Depth range: every covered pixel (position.w != 0; background excluded) of the tile puts its
//      view depth zView = -(viewMatrix * position).z into shared atomic min/max (non-negative floats
//      order like their bit patterns, so atomicMin/atomicMax on floatBitsToUint are exact).
//   2. Tile frustum in world space (Gribb-Hartmann): with M = proj * view and r_i its rows, a point p
//      (w = r_3 . (p, 1) > 0) projects inside the tile's NDC x range [a, b] iff (r_0 - a r_3) . (p, 1) >= 0
//      and (b r_3 - r_0) . (p, 1) >= 0; the same with r_1 for y. The four planes are normalised, so
//      plane . (c, 1) is the signed distance of a light centre c. The depth range is the slab
//      zMin <= zView <= zMax (zView is a distance too: the view matrix is rigid).
//   3. Culling, conservative: light (c, R) is kept unless it lies wholly outside one plane or the slab:
//      dist_k(c) >= -(R + pad) for the four planes and zView(c) + R + pad >= zMin, zView(c) - R - pad <= zMax.
//      A light reaches a stored point s only if |c - s| < R (lighting.glsl's window is exactly 0 beyond
//      R), and dist_k(s) >= -e where e bounds how far s may stray from the pixel-edge frustum: s is the
//      half-float rounding of a point projecting to a pixel centre, |s - x| <= sqrt(3) 2^-11 max|x_i|.
//      pad = 2^-9 * (largest |coordinate| of the tile's stored positions) covers that twice over, plus
//      a relative 2^-16 of |c| + R for the float arithmetic of the test itself.
//   4. Lights are culled in chunks of 256 (one light per thread) into a 256-entry shared list, the
//      tile's pixels shade with that chunk's list, and the next chunk reuses the list: the list never
//      overflows, so no light is ever dropped, whatever the count.
//   5. Each pixel writes its linear lit value (ambient * albedo + the sum of its tile's lights, the
//      formula of lighting.glsl, unchanged) to an RGBA32F storage image; resolve.frag then writes the
//      target through viewOutput(), exactly like lighting.frag. Pixels outside the image (sizes not a
//      multiple of 16) take part in the barriers but read and write nothing.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

const uint kTileSize = 16u;
const uint kChunk = kTileSize * kTileSize;  // lights tested per chunk: one per thread
const float kStoragePad = 1.0 / 512.0;      // 2^-9: twice the half-float rounding bound
const float kArithmeticPad = 1.0 / 65536.0;

layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;
/// The linear lit value per pixel (resolve.frag reads it).
layout(set = 2, binding = 0, rgba32f) uniform writeonly image2D litImage;

shared uint tileMinDepthBits;  // floatBitsToUint of the covered pixels' smallest zView
shared uint tileMaxDepthBits;  // ... largest zView
shared uint tileMaxAbsBits;    // ... largest |coordinate| of their stored positions
shared uint tileLightCount;    // entries of tileLights for the current chunk
shared uint tileLights[kChunk];

/// The normalised plane a . (p, 1) >= 0.
vec4 normalisedPlane(vec4 a) { return a / length(a.xyz); }

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = pixel.x < int(frame.width) && pixel.y < int(frame.height);
  uint thread = gl_LocalInvocationIndex;
  if (thread == 0u) {
    tileMinDepthBits = floatBitsToUint(1.0 / 0.0);
    tileMaxDepthBits = 0u;
    tileMaxAbsBits = 0u;
    tileLightCount = 0u;
  }
  barrier();

  vec4 viewRow2 = vec4(frame.viewMatrix[0][2], frame.viewMatrix[1][2], frame.viewMatrix[2][2], frame.viewMatrix[3][2]);
  GSample g = GSample(vec4(0.0), vec4(0.0), vec4(0.0));
  if (inside) g = GSample(texelFetch(gPosition, pixel, 0), texelFetch(gNormal, pixel, 0), texelFetch(gAlbedo, pixel, 0));
  bool covered = inside && g.position.w != 0.0;
  if (covered) {
    float zView = max(-dot(viewRow2, vec4(g.position.xyz, 1.0)), 0.0);
    atomicMin(tileMinDepthBits, floatBitsToUint(zView));
    atomicMax(tileMaxDepthBits, floatBitsToUint(zView));
    vec3 a = abs(g.position.xyz);
    atomicMax(tileMaxAbsBits, floatBitsToUint(max(a.x, max(a.y, a.z))));
  }
  barrier();

  vec3 lit = vec3(0.0);
  bool tileHasSurface = tileMinDepthBits != floatBitsToUint(1.0 / 0.0);  // the same in every thread
  if (frame.view == kViewComposite && tileHasSurface) {
    vec3 x = g.position.xyz;
    vec3 N = g.normal.xyz;
    vec3 V = normalize(frame.cameraPosition.xyz - x);
    if (covered) lit = ambientTerm(frame.ambient.rgb, g.albedo.rgb);

    // The tile's pixel edges in NDC (the viewport maps NDC [-1, 1] to [0, width] and [0, height]).
    uvec2 tile = gl_WorkGroupID.xy * kTileSize;
    vec2 lo = vec2(tile) / vec2(frame.width, frame.height) * 2.0 - 1.0;
    vec2 hi = vec2(min(tile + kTileSize, uvec2(frame.width, frame.height))) / vec2(frame.width, frame.height) * 2.0 - 1.0;
    mat4 rows = transpose(frame.proj * frame.viewMatrix);  // rows[i] = row i of world -> clip
    vec4 planes[4] = vec4[4](normalisedPlane(rows[0] - lo.x * rows[3]), normalisedPlane(hi.x * rows[3] - rows[0]),
                                   normalisedPlane(rows[1] - lo.y * rows[3]), normalisedPlane(hi.y * rows[3] - rows[1]));
    float zMin = uintBitsToFloat(tileMinDepthBits), zMax = uintBitsToFloat(tileMaxDepthBits);
    float storagePad = kStoragePad * uintBitsToFloat(tileMaxAbsBits);

    for (uint base = 0u; base < lights.count; base += kChunk) {
      // Cull: thread t tests light base + t.
      uint i = base + thread;
      if (i < lights.count) {
        vec3 c = lights.items[i].positionRadius.xyz;
        float R = lights.items[i].positionRadius.w;
        float reach = R + storagePad + kArithmeticPad * (length(c) + R);
        float zc = -dot(viewRow2, vec4(c, 1.0));
        bool touches = zc + reach >= zMin && zc - reach <= zMax;
        for (int k = 0; k < 4; ++k) touches = touches && dot(planes[k], vec4(c, 1.0)) >= -reach;
        if (touches) tileLights[atomicAdd(tileLightCount, 1u)] = i;
      }
      barrier();
      // Shade: every covered pixel of the tile with this chunk's list.
      if (covered) {
        for (uint k = 0u; k < tileLightCount; ++k) {
          lit += pointLightContribution(lights.items[tileLights[k]], x, N, V, g.albedo.rgb, g.albedo.a, g.normal.w);
        }
      }
      barrier();
      if (thread == 0u) tileLightCount = 0u;
      barrier();
    }
  }
  if (inside) imageStore(litImage, pixel, vec4(lit, 1.0));
}
