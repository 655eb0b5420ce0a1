#version 450
// Test shader (tests/gpu): a line-topology pipeline.
// Unlit coloured lines: the push-constant colour, as is.
layout(push_constant) uniform Line {
  mat4 clipFromObject;
  vec4 color;
} line;

layout(location = 0) out vec4 outColor;

void main() { outColor = line.color; }
