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
  if (position.w == 0.0) discard;
  // Beyond the radius the term is exactly 0: skip the other fetches and the formula.
  if (!sphereMayReach(inSphere, position.xyz)) discard;
  vec4 normal = texelFetch(gNormal, texel, 0);
  vec4 albedo = texelFetch(gAlbedo, texel, 0);
  vec3 V = normalize(frame.cameraPosition.xyz - position.xyz);
  PointLight light = PointLight(inSphere, inColour);
  outLinear = vec4(pointLightContribution(light, position.xyz, normal.xyz, V, albedo.rgb, albedo.a, normal.w), 0.0);
}
