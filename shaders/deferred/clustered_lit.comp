#version 450
// `deferred-clustered`, last compute pass where the target cannot be a storage image (a window's
// swapchain, an *_SRGB target): shades every pixel with its cluster's lights (cluster_shade.glsl)
// and writes the linear lit value to an RGBA32F storage image, which resolve.frag then encodes with
// viewOutput(), as for deferred-tiled.
#extension GL_GOOGLE_include_directive : require

/// The linear lit value per pixel (resolve.frag reads it).
layout(set = 3, binding = 0, rgba32f) uniform writeonly image2D outputImage;
#define CLUSTER_OUTPUT(g, lit) vec4(lit, 1.0)

#include "cluster_shade.glsl"
