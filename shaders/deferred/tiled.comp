#version 450
// `deferred-tiled`, second pass, where the target can be a storage image (an R8G8B8A8_UNORM target
// with STORAGE usage, e.g. every offscreen target): culls per tile and shades every pixel
// (tiled_shade.glsl), then writes the frame itself, viewOutput() of the G-buffer texel and the lit
// value, the same encoding, background and view rules as lighting.frag. No full-screen fragment
// pass follows.
#extension GL_GOOGLE_include_directive : require

/// The target image (UNORM: viewOutput sRGB-encodes the colours itself, frame.encodeSrgb = 1).
layout(set = 3, binding = 0, rgba8) uniform writeonly image2D outputImage;
#define TILED_OUTPUT(g, lit) viewOutput(g, lit)

#include "tiled_shade.glsl"
