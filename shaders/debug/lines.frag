#version 450
// The collider debugger's lines: the vertex colour, unlit.
layout(location = 0) in vec4 inColour;
layout(location = 0) out vec4 outColour;

void main() { outColour = inColour; }
