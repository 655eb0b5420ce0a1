#version 450
// Forward renderer, fragment stage: Blinn–Phong over every point light (lighting.glsl), or one of
// the debug views (forward_interface.glsl).
#extension GL_GOOGLE_include_directive : require
#include "forward_interface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outColor;

void main() {
  vec3 N = normalize(inWorldNormal);
  vec3 albedo = texture(albedoTexture, inUv).rgb * instance.colorSpecular.rgb;
  vec3 color;
  if (instance.view == kViewAlbedo) {
    color = albedo;
  } else if (instance.view == kViewNormal) {
    color = N * 0.5 + 0.5;
  } else if (instance.view == kViewPosition) {
    color = inWorldPosition;
  } else if (instance.view == kViewDepth) {
    float zView = -(frame.view * vec4(inWorldPosition, 1.0)).z;
    color = vec3((zView - frame.nearPlane) / (frame.farPlane - frame.nearPlane));
  } else {
    vec3 V = normalize(frame.cameraPosition.xyz - inWorldPosition);
    color = ambientTerm(frame.ambient.rgb, albedo);
    for (uint i = 0u; i < lights.count; ++i) {
      color += pointLightContribution(lights.items[i], inWorldPosition, N, V, albedo, instance.colorSpecular.a,
                                      instance.shininess);
    }
  }
  outColor = vec4(outputColor(color), 1.0);
}
