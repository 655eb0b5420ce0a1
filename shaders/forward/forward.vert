#version 450
// Forward renderer, vertex stage: world position and normal for per-pixel lighting.
#extension GL_GOOGLE_include_directive : require
#include "forward_interface.glsl"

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
  gl_Position = frame.proj * frame.view * world;
}
