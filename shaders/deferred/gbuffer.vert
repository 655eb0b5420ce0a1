#version 450
// Deferred G-buffer pass, vertex stage: world position and normal (as forward.vert).
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

/// Per instance (push constants, 88 bytes; fw::render::InstancePush, `view` unused here).
layout(push_constant) uniform Instance {
  mat4 model;
  vec4 colorSpecular;  // rgb = albedo multiplier, a = specular intensity
  float shininess;
  uint view;
} instance;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec2 outUv;

void main() {
  vec4 world = instance.model * vec4(inPosition, 1.0);
  // Note: normals transform with the inverse transpose, so non-uniform scale keeps them perpendicular.
  mat3 normalMatrix = transpose(inverse(mat3(instance.model)));
  outWorldPosition = world.xyz;
  outWorldNormal = normalMatrix * inNormal;
  outUv = inUv;
  gl_Position = frame.proj * frame.viewMatrix * world;
}
