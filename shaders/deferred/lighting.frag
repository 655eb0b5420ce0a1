#version 450
// `deferred` lighting pass: a full-screen triangle; each pixel reads its G-buffer texel (texelFetch,
// no filtering) and loops over every light (lighting.glsl), or writes a view of the G-buffer.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;

layout(location = 0) out vec4 outColor;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  GSample g = GSample(texelFetch(gPosition, texel, 0), texelFetch(gNormal, texel, 0), texelFetch(gAlbedo, texel, 0));
  outColor = deferredPixel(g);
}
