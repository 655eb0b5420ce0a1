#version 450
// `deferred-tiled`, second pass where the target cannot be a storage image (a window's swapchain, an
// *_SRGB target): culls per tile and shades every pixel (tiled_shade.glsl), then writes the linear
// lit value to an RGBA32F storage image, which resolve.frag then encodes with viewOutput().
#extension GL_GOOGLE_include_directive : require

/// The linear lit value per pixel (resolve.frag reads it).
layout(set = 3, binding = 0, rgba32f) uniform writeonly image2D outputImage;
#define TILED_OUTPUT(g, lit) vec4(lit, 1.0)

#include "tiled_shade.glsl"
