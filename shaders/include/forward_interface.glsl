// Resources of the forward shaders (shared by forward.vert and forward.frag; the C++ mirror is
// fw::render::FrameUniforms / InstancePush in framework/render/include/fw/render/forward_renderer.hpp and
// gpu_scene.hpp, the light buffer in light_buffer.hpp).
#ifndef TESTBED_FORWARD_INTERFACE_GLSL
#define TESTBED_FORWARD_INTERFACE_GLSL

#include "lighting.glsl"
#include "position_view.glsl"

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

/// Every point light (set 0, binding 1): any count.
layout(std430, set = 0, binding = 1) readonly buffer Lights {
  uint count;
  uint pad1, pad2, pad3;
  PointLight items[];
} lights;

/// Albedo texture of the instance (set 1, binding 0); a 1x1 white texture when it has none.
layout(set = 1, binding = 0) uniform sampler2D albedoTexture;

// Debug views, selected per draw by Instance.view.
const uint kViewComposite = 0u;  // the lit frame (lighting.glsl), sRGB-encoded
const uint kViewAlbedo = 1u;     // albedo (texture * colour), unlit, sRGB-encoded like the composite
const uint kViewNormal = 2u;     // N * 0.5 + 0.5, world space, linear (data)
const uint kViewPosition = 3u;   // world position over the scene's bounds (position_view.glsl), linear (data)
const uint kViewDepth = 4u;      // linear view depth: (z_view - near) / (far - near), grey, linear (data)
const uint kViewSpecular = 5u;   // the instance's specular intensity, grey, linear (data)

/// Per instance (push constants, 88 bytes).
layout(push_constant) uniform Instance {
  mat4 model;
  vec4 colorSpecular;  // rgb = albedo multiplier, a = specular intensity
  float shininess;
  uint view;           // one of kView*
} instance;

#endif
