#version 450
// The bare lighting kernel of `testbed bench-lights` ("kernel" rows): the floor that the deferred
// full-screen loop is compared with. One invocation per pixel (8x8 work groups) of a G-buffer held in storage buffers
// (the same texel values as the real frame's, stored unpacked as vec4s), every light on every
// covered pixel (brute force, lighting.glsl's pointLightContribution, unchanged), the sum written
// out so the loop cannot be optimised away. No texture fetches, no rasterisation, no output
// encoding: only the formula and the memory traffic it needs.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(local_size_x = 8, local_size_y = 8) in;  // 8x8 pixel tiles, as a rasteriser shades them

layout(std430, set = 0, binding = 0) readonly buffer Positions { vec4 position[]; };  // xyz, w = 1 covered, 0 background
layout(std430, set = 0, binding = 1) readonly buffer Normals { vec4 normal[]; };      // unit normal, w = shininess
layout(std430, set = 0, binding = 2) readonly buffer Albedos { vec4 albedo[]; };      // linear albedo, a = specular
layout(std430, set = 0, binding = 3) readonly buffer Lights {
  uint count;
  uint pad1, pad2, pad3;
  PointLight items[];
} lights;
layout(std430, set = 0, binding = 4) writeonly buffer Sums { vec4 sums[]; };  // the lit linear colour per pixel

layout(push_constant) uniform Push {
  vec4 cameraPosition;  // xyz
  vec4 ambient;         // rgb
  uint width;           // the G-buffer's extent; pixel (x, y) is element y * width + x
  uint height;
} push;

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= push.width || pixel.y >= push.height) return;
  uint i = pixel.y * push.width + pixel.x;
  vec4 p = position[i];
  if (p.w == 0.0) {  // background: the full-screen pass shades nothing there either
    sums[i] = vec4(0.0);
    return;
  }
  vec4 n = normal[i];
  vec4 a = albedo[i];
  vec3 V = normalize(push.cameraPosition.xyz - p.xyz);
  vec3 color = ambientTerm(push.ambient.rgb, a.rgb);
  for (uint l = 0u; l < lights.count; ++l) {
    color += pointLightContribution(lights.items[l], p.xyz, n.xyz, V, a.rgb, a.a, n.w);
  }
  sums[i] = vec4(color, 1.0);
}
