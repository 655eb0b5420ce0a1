#version 450
// Deferred G-buffer pass, fragment stage: writes the four attachments at once (layout in
// deferred_interface.glsl: shininess rides in normal.w, specular intensity in albedo.a).
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(push_constant) uniform Instance {
  mat4 model;
  vec4 colorSpecular;
  float shininess;
  uint view;
} instance;

/// Albedo texture of the instance (set 1, binding 0); a 1x1 white texture when it has none.
layout(set = 1, binding = 0) uniform sampler2D albedoTexture;

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;

void main() {
  vec3 albedo = texture(albedoTexture, inUv).rgb * instance.colorSpecular.rgb;
  // Position and normal go out as the floats forward.frag lights (RGBA32F stores them exactly).
  outPosition = vec4(inWorldPosition, 1.0);  // w = 1 marks a covered pixel (cleared to 0)
  outNormal = vec4(normalize(inWorldNormal), instance.shininess);
  // Rounded here (roundToHalf, ties to even) so that the RGBA16F store is exact on every device.
  outAlbedo = roundToHalf(clamp(vec4(albedo, instance.colorSpecular.a), 0.0, 1.0));
}
