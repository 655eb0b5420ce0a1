// Resources of the forward shaders (shared by forward.vert and forward.frag; the C++ mirror is
// fw::render::FrameUniforms / InstancePush in framework/render/include/fw/render/forward_renderer.hpp and
// gpu_scene.hpp, the light buffer in light_buffer.hpp).
#ifndef TESTBED_FORWARD_INTERFACE_GLSL
#define TESTBED_FORWARD_INTERFACE_GLSL

#include "light_buffer.glsl"
#include "lighting.glsl"
#include "position_view.glsl"
#include "views.glsl"

/// Per frame (set 0, binding 0).
layout(std140, set = 0, binding = 0) uniform FrameUniforms {
  mat4 view;
  mat4 proj;
  vec4 cameraPosition;  // xyz, w = 1
  vec4 ambient;         // rgb
  float nearPlane;
  float farPlane;
  uint lightCount;      // mirrors lights.count
  uint encodeSrgb;      // 1: the shader sRGB-encodes composite/albedo (UNORM target); 0: the target is *_SRGB
  vec4 boundsMin;       // xyz: the scene's bounds (fw::scene::sceneBounds), for the position view
  vec4 boundsMax;
} frame;

/// Albedo texture of the instance (set 1, binding 0); a 1x1 white texture when it has none.
layout(set = 1, binding = 0) uniform sampler2D albedoTexture;

/// Per instance (push constants, 88 bytes).
layout(push_constant) uniform Instance {
  mat4 model;
  vec4 colorSpecular;  // rgb = albedo multiplier, a = specular intensity
  float shininess;
  uint view;           // one of kView*
} instance;

#endif
