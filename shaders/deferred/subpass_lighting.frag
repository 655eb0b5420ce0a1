#version 450
// `deferred-subpass` lighting subpass: a full-screen triangle; each pixel reads its own G-buffer
// values as input attachments (subpassLoad: the same pixel, no sampler, no filtering; written by
// subpass 0 of the same render pass) and shades them exactly as `deferred` does (deferredPixel in
// deferred_interface.glsl: every light, or one of the views).
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(input_attachment_index = 0, set = 1, binding = 0) uniform subpassInput gPosition;
layout(input_attachment_index = 1, set = 1, binding = 1) uniform subpassInput gNormal;
layout(input_attachment_index = 2, set = 1, binding = 2) uniform subpassInput gAlbedo;

layout(location = 0) out vec4 outColor;

void main() {
  outColor = deferredPixel(GSample(subpassLoad(gPosition), subpassLoad(gNormal), subpassLoad(gAlbedo)));
}
