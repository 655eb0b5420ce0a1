#version 450
// G-buffer geometry pass (DESIGN.md): no lighting here, only what the lighting pass needs.
//   location 0 -> position RGBA16F: world position, w = 1 (0 where nothing was drawn: the clear value)
//   location 1 -> normal   RGBA16F: unit world normal, w unused
//   location 2 -> albedo   RGBA8:   linear albedo, a = specular intensity
// Runs behind forward.vert (same interface); the shininess travels in normal.w.
#extension GL_GOOGLE_include_directive : require
#include "forward_interface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;

void main() {
  outPosition = vec4(inWorldPosition, 1.0);
  outNormal = vec4(normalize(inWorldNormal), instance.shininess);
  outAlbedo = vec4(texture(albedoTexture, inUv).rgb * instance.colorSpecular.rgb, instance.colorSpecular.a);
}
