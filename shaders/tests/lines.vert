#version 450
// Test shader (tests/gpu): a line-topology pipeline.
// Unlit coloured lines (wireframes: collider outlines, debug geometry). Position only (location 0);
// push constants: the full clip-from-object matrix and a colour.
layout(location = 0) in vec3 inPosition;

layout(push_constant) uniform Line {
  mat4 clipFromObject;  // proj * view * world
  vec4 color;
} line;

void main() { gl_Position = line.clipFromObject * vec4(inPosition, 1.0); }
