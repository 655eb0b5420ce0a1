#version 450
layout(early_fragment_tests) in;
layout(location = 0) flat in vec4 inSphere;
layout(location = 1) flat in vec4 inColour;
layout(location = 0) out vec4 outLinear;
void main() { outLinear = vec4(0.0); }
