// Resources of the deferred shaders (shaders/deferred/; the C++ mirrors are fw::render::DeferredUniforms
// in framework/render/include/fw/render/deferred_frame.hpp and InstancePush in gpu_scene.hpp).
//
// Views (frame.view), written by viewOutput from the G-buffer texel:
//   composite, albedo  colours: sRGB-encoded (lighting.glsl, "Output")
//   normal             stored normal * 0.5 + 0.5
//   position           stored world position over the scene's bounds [boundsMin, boundsMax]
//                      (fw::scene::sceneBounds, the world AABB of every instance's mesh vertices):
//                      per axis (p - boundsMin) / (boundsMax - boundsMin), 0.5 on an axis where the
//                      scene is flat (position_view.glsl); red = +X, green = +Y, blue = +Z
//   depth              (z_view - near) / (far - near) of the stored position, grey
//   specular           the stored specular intensity (albedo alpha), grey
// Data views (all but composite and albedo) are written linear, round(255 * clamp(v, 0, 1)).
//
// G-buffer layout (docs/rendering.md, "G-buffer"; 40 bytes per pixel and the depth's 4):
//   position RGBA32F  xyz = world position,   w = 1 where a triangle wrote the pixel, 0 = background
//   normal   RGBA32F  xyz = unit world normal, w = shininess (the Blinn-Phong exponent)
//   albedo   RGBA16F  rgb = linear albedo (texture * instance colour), a = specular intensity, both
//                     rounded to half by roundToHalf (half floats keep dark colours' precision)
//   depth    D32      the fragment depth (only the G-buffer pass and the overlay test against it)
#ifndef TESTBED_DEFERRED_INTERFACE_GLSL
#define TESTBED_DEFERRED_INTERFACE_GLSL

#include "light_buffer.glsl"
#include "lighting.glsl"
#include "position_view.glsl"
#include "views.glsl"

/// Per frame (set 0, binding 0), shared by every deferred pass.
layout(std140, set = 0, binding = 0) uniform FrameUniforms {
  mat4 viewMatrix;
  mat4 proj;
  vec4 cameraPosition;  // xyz, w = 1
  vec4 ambient;         // rgb
  vec4 clearColor;      // rgb as stored for the background (already decoded for an *_SRGB target)
  float nearPlane;
  float farPlane;
  uint lightCount;      // mirrors lights.count
  uint encodeSrgb;      // 1: the shader sRGB-encodes composite/albedo (UNORM target); 0: the target is *_SRGB
  uint view;            // one of kView*
  uint width;           // the target's extent
  uint height;
  uint pad0;
  vec4 boundsMin;       // xyz: the scene's bounds (fw::scene::sceneBounds), for the position view
  vec4 boundsMax;
} frame;

/// `x` rounded to the nearest half float (ties to even), returned as the float of that value, so
/// that the RGBA16F store is exact whatever rounding the device's float -> half conversion uses
/// (lavapipe truncates toward zero; the Vulkan spec allows either). This makes every device store
/// the values the CPU reference's roundToHalf computes. Finite |x| < 65520 only (G-buffer data).
float roundToHalf(float x) {
  if (x == 0.0) return x;
  // The half step around x is 2^(E - 10) with E = floor(log2|x|), at least 2^-24 (subnormals).
  int E = max(int((floatBitsToUint(x) >> 23) & 0xffu) - 127, -14);
  return ldexp(roundEven(ldexp(x, 10 - E)), E - 10);
}

vec3 roundToHalf(vec3 v) { return vec3(roundToHalf(v.x), roundToHalf(v.y), roundToHalf(v.z)); }

vec4 roundToHalf(vec4 v) { return vec4(roundToHalf(v.xyz), roundToHalf(v.w)); }

/// One G-buffer texel, as the lighting passes read it.
struct GSample {
  vec4 position;
  vec4 normal;
  vec4 albedo;
};

/// The value a lighting pass writes for view frame.view from one G-buffer texel; `lit` is the
/// composite's linear colour (ignored by the other views). Background texels give the clear colour.
vec4 viewOutput(GSample g, vec3 lit) {
  if (g.position.w == 0.0) return vec4(frame.clearColor.rgb, 1.0);
  vec3 color;
  bool isData = true;
  if (frame.view == kViewAlbedo) {
    color = g.albedo.rgb;
    isData = false;
  } else if (frame.view == kViewNormal) {
    color = g.normal.xyz * 0.5 + 0.5;
  } else if (frame.view == kViewPosition) {
    color = positionViewColor(g.position.xyz, frame.boundsMin.xyz, frame.boundsMax.xyz);
  } else if (frame.view == kViewDepth) {
    float zView = -(frame.viewMatrix * vec4(g.position.xyz, 1.0)).z;
    color = vec3((zView - frame.nearPlane) / (frame.farPlane - frame.nearPlane));
  } else if (frame.view == kViewSpecular) {
    color = vec3(g.albedo.a);
  } else {
    color = lit;
    isData = false;
  }
  // As forward.frag: colours sRGB-encoded on a UNORM target, data views linear; on an *_SRGB
  // target (which encodes on store) colours go out linear and data views pre-decoded.
  color = clamp(color, 0.0, 1.0);
  if (frame.encodeSrgb != 0u) return vec4(isData ? color : outputColor(color), 1.0);
  return vec4(isData ? srgbDecode(color) : color, 1.0);
}

/// ambient * albedo + every light of `lights` at texel g (lighting.glsl).
vec3 shadeAll(GSample g) {
  vec3 x = g.position.xyz;
  vec3 N = g.normal.xyz;
  vec3 V = normalize(frame.cameraPosition.xyz - x);
  vec3 color = ambientTerm(frame.ambient.rgb, g.albedo.rgb);
  for (uint i = 0u; i < lights.count; ++i) {
    color += pointLightContribution(lights.items[i], x, N, V, g.albedo.rgb, g.albedo.a, g.normal.w);
  }
  return color;
}

/// What every full-screen deferred pass writes for one G-buffer texel: the lit composite (every
/// light, shadeAll) or the view frame.view of it (viewOutput).
vec4 deferredPixel(GSample g) {
  vec3 lit = (frame.view == kViewComposite && g.position.w != 0.0) ? shadeAll(g) : vec3(0.0);
  return viewOutput(g, lit);
}

#endif
