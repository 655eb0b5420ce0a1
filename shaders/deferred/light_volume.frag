#version 450
// `deferred-volumes`: one fragment per (pixel, light) the proxy covers; shades the pixel's G-buffer
// texel with that light only (lighting.glsl; exactly 0 outside its radius) and adds it to the linear
// accumulation image (blend ONE, ONE). The background adds nothing.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;

layout(location = 0) flat in uint inLight;

layout(location = 0) out vec4 outLinear;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 position = texelFetch(gPosition, texel, 0);
  if (position.w == 0.0) discard;
  vec4 normal = texelFetch(gNormal, texel, 0);
  vec4 albedo = texelFetch(gAlbedo, texel, 0);
  vec3 V = normalize(frame.cameraPosition.xyz - position.xyz);
  outLinear = vec4(pointLightContribution(lights.items[inLight], position.xyz, normal.xyz, V, albedo.rgb, albedo.a,
                                          normal.w), 0.0);
}
