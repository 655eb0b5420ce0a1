#version 450
// Forward renderer, fragment stage: Blinn–Phong over every point light (lighting.glsl), or one of
// the debug views (forward_interface.glsl). Colours leave sRGB-encoded, data views linear.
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
  bool isData = true;  // debug views of data are written as the linear values
  if (instance.view == kViewAlbedo) {
    color = albedo;
    isData = false;
  } else if (instance.view == kViewNormal) {
    color = N * 0.5 + 0.5;
  } else if (instance.view == kViewPosition) {
    color = positionViewColor(inWorldPosition, frame.boundsMin.xyz, frame.boundsMax.xyz);
  } else if (instance.view == kViewDepth) {
    float zView = -(frame.view * vec4(inWorldPosition, 1.0)).z;
    color = vec3((zView - frame.nearPlane) / (frame.farPlane - frame.nearPlane));
  } else if (instance.view == kViewSpecular) {
    color = vec3(instance.colorSpecular.a);
  } else {
    vec3 V = normalize(frame.cameraPosition.xyz - inWorldPosition);
    color = ambientTerm(frame.ambient.rgb, albedo);
    for (uint i = 0u; i < lights.count; ++i) {
      color += pointLightContribution(lights.items[i], inWorldPosition, N, V, albedo, instance.colorSpecular.a,
                                      instance.shininess);
    }
    isData = false;
  }
  // Note: colours (composite, albedo) are sRGB-encoded for display (lighting.glsl, "Output"); data
  // views keep their linear values. An *_SRGB target encodes on store itself, so there the colours
  // go out linear and the data views are pre-decoded, which stores the same bytes as a UNORM target.
  color = clamp(color, 0.0, 1.0);
  if (frame.encodeSrgb != 0u) {
    outColor = vec4(isData ? color : outputColor(color), 1.0);
  } else {
    outColor = vec4(isData ? srgbDecode(color) : color, 1.0);
  }
}
