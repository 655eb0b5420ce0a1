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
  // Rounded here (roundToHalf, ties to even) so that the half-float store is exact on every device.
  outPosition = vec4(roundToHalf(inWorldPosition), 1.0);  // w = 1 marks a covered pixel (cleared to 0)
  outNormal = vec4(roundToHalf(normalize(inWorldNormal)), roundToHalf(instance.shininess));
  // Rounded to k / 255 here (the UNORM8 rule round(255 v)), so the store is exact on every device.
  outAlbedo = roundEven(clamp(vec4(albedo, instance.colorSpecular.a), 0.0, 1.0) * 255.0) / 255.0;
}
