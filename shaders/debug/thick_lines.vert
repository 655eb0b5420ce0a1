#version 450
// The collider debugger's thick lines (framework/debug, docs/debugger.md, "Thick lines"): each
// line of the fw::debug::LineVertex storage buffer (as lines.vert reads it) becomes a quad of two
// triangles, `widthPixels` wide and extended by half the width past each end (square caps), built
// in screen space so that its width is the same in pixels everywhere. Six vertices per line:
// gl_VertexIndex / 6 is the line, gl_VertexIndex % 6 the corner.
struct LineVertex {
  float x, y, z;
  uint rgba8;
  uint tag;
};

layout(std430, set = 0, binding = 0) readonly buffer Lines { LineVertex lines[]; };

layout(push_constant) uniform Push {
  mat4 clipFromWorld;  // proj * view
  vec4 colourScale;    // multiplies the vertex colour
  vec2 viewport;       // framebuffer size in pixels
  float widthPixels;   // quad width
} push;

layout(location = 0) out vec4 outColour;

void main() {
  const int line = gl_VertexIndex / 6, corner = gl_VertexIndex % 6;
  const LineVertex a = lines[2 * line], b = lines[2 * line + 1];
  vec4 ca = push.clipFromWorld * vec4(a.x, a.y, a.z, 1.0);
  vec4 cb = push.clipFromWorld * vec4(b.x, b.y, b.z, 1.0);
  // Note: an end behind the eye has no screen position; slide it along the line to just in
  // front of the eye (w = kFront), where near-plane clipping removes what lies before the plane.
  const float kFront = 1e-4;
  if (ca.w < kFront && cb.w < kFront) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // wholly behind: outside the clip volume
    outColour = vec4(0.0);
    return;
  }
  if (ca.w < kFront) ca = mix(ca, cb, (kFront - ca.w) / (cb.w - ca.w));
  if (cb.w < kFront) cb = mix(cb, ca, (kFront - cb.w) / (ca.w - cb.w));
  const vec2 halfViewport = 0.5 * push.viewport;
  const vec2 sa = ca.xy / ca.w * halfViewport, sb = cb.xy / cb.w * halfViewport;  // pixels from the centre
  const float len = length(sb - sa);
  const vec2 along = len > 0.0 ? (sb - sa) / len : vec2(1.0, 0.0);
  const vec2 across = vec2(-along.y, along.x);
  // Corners 0 1 2 / 3 4 5: (a,-) (b,-) (b,+) / (a,-) (b,+) (a,+).
  const bool atB = corner == 1 || corner == 2 || corner == 4;
  const float side = (corner == 2 || corner == 4 || corner == 5) ? 1.0 : -1.0;
  vec4 c = atB ? cb : ca;
  const vec2 offset = 0.5 * push.widthPixels * (across * side + along * (atB ? 1.0 : -1.0));
  c.xy += offset / halfViewport * c.w;
  gl_Position = c;
  outColour = unpackUnorm4x8(atB ? b.rgba8 : a.rgba8) * push.colourScale;
}
