#version 450
// The collider debugger's lines (framework/debug, docs/debugger.md): a LINE_LIST pulled from a
// storage buffer of fw::debug::LineVertex (20 bytes: position, RGBA8 with red in the lowest byte,
// collider tag), so the 20-byte record needs no vertex-input description. Push constants: the
// clip-from-world matrix and a colour scale (1 for visible lines, the dim factor for the hidden
// lines of the hidden-line mode).
struct LineVertex {
  float x, y, z;
  uint rgba8;
  uint tag;
};

layout(std430, set = 0, binding = 0) readonly buffer Lines { LineVertex lines[]; };

layout(push_constant) uniform Push {
  mat4 clipFromWorld;  // proj * view
  vec4 colourScale;    // multiplies the vertex colour
} push;

layout(location = 0) out vec4 outColour;

void main() {
  const LineVertex v = lines[gl_VertexIndex];
  gl_Position = push.clipFromWorld * vec4(v.x, v.y, v.z, 1.0);
  outColour = unpackUnorm4x8(v.rgba8) * push.colourScale;  // the first component is the lowest byte
}
