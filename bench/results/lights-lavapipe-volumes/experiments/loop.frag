#version 450
// `deferred-volumes`: one fragment per (pixel, light) the proxy covers; shades the pixel's G-buffer
// texel with that light only (lighting.glsl; exactly 0 outside its radius) and adds it to the linear
// accumulation image (blend ONE, ONE). The background adds nothing.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "light_reach.glsl"

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;

// Early tests: the depth test (where the pipeline has one) rejects before the G-buffer fetches.
layout(early_fragment_tests) in;

layout(location = 0) flat in vec4 inSphere;  // the light (light_volume.vert)
layout(location = 1) flat in vec4 inColour;

layout(location = 0) out vec4 outLinear;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 position = texelFetch(gPosition, texel, 0);
  bool lit = position.w != 0.0 && sphereMayReach(inSphere, position.xyz);
  if (!lit) discard;
  vec3 sum = vec3(0.0);
  // A loop, not an if: llvmpipe branches around a loop whose every lane has left it.
  for (int i = 0; i < 1 && lit; ++i) {
    vec4 normal = texelFetch(gNormal, texel, 0);
    vec4 albedo = texelFetch(gAlbedo, texel, 0);
    vec3 V = normalize(frame.cameraPosition.xyz - position.xyz);
    PointLight light = PointLight(inSphere, inColour);
    sum = pointLightContribution(light, position.xyz, normal.xyz, V, albedo.rgb, albedo.a, normal.w);
  }
  outLinear = vec4(sum, 0.0);
}
