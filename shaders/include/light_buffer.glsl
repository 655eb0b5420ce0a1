// The light buffer every lit pass binds at set 0, binding 1: a 16-byte header, then one PointLight
// (lighting.glsl) per light, any count. The C++ mirror is fw::render::GpuLightsHeader and
// GpuPointLight in framework/render/include/fw/render/light_buffer.hpp.
#ifndef TESTBED_LIGHT_BUFFER_GLSL
#define TESTBED_LIGHT_BUFFER_GLSL

#include "lighting.glsl"

/// Every point light (set 0, binding 1).
layout(std430, set = 0, binding = 1) readonly buffer Lights {
  uint count;
  uint pad1, pad2, pad3;
  PointLight items[];
} lights;

#endif
