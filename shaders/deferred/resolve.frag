#version 450
// `deferred-tiled` and `deferred-volumes` resolve: a full-screen triangle; each pixel reads the
// linear lit value its mode left in the lit image (RGBA32F or RGBA16F: ambient * albedo + the
// lights) and its G-buffer texel, and writes viewOutput() of them: the same encoding, background and
// view rules as lighting.frag, so only the lit value's summation differs between the modes.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(set = 1, binding = 0) uniform sampler2D gPosition;
layout(set = 1, binding = 1) uniform sampler2D gNormal;
layout(set = 1, binding = 2) uniform sampler2D gAlbedo;
/// The linear lit value per pixel (composite view only; the other views ignore it).
layout(set = 2, binding = 0) uniform sampler2D litImage;

layout(location = 0) out vec4 outColor;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  GSample g = GSample(texelFetch(gPosition, texel, 0), texelFetch(gNormal, texel, 0), texelFetch(gAlbedo, texel, 0));
  outColor = viewOutput(g, texelFetch(litImage, texel, 0).rgb);
}
