#version 450
// `deferred-volumes`, first draw into the linear accumulation image: ambient * albedo for covered
// pixels, 0 for the background; the light volumes then add each light on top (ONE, ONE).
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;

layout(location = 0) out vec4 outLinear;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  bool covered = texelFetch(gPosition, texel, 0).w != 0.0;
  outLinear = vec4(covered ? ambientTerm(frame.ambient.rgb, texelFetch(gAlbedo, texel, 0).rgb) : vec3(0.0), 0.0);
}
