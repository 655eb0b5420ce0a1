#version 450
// `deferred-volumes`: one instance per light (gl_InstanceIndex indexes the light buffer) of a unit
// sphere proxy whose inscribed radius is >= 1, scaled by the light's radius: the proxy covers the
// whole light sphere. The pipeline draws back faces only (front faces culled), so each pixel whose
// camera ray leaves the proxy in front of the camera gets at most one fragment (a convex proxy is left
// exactly once), wherever the camera is, inside the volume included; and every surface point inside
// the light sphere lies before that exit point along its ray.
//   depthTested = 1 (the device has depthClamp): the G-buffer's projection, depth clamped instead
//   of clipped, and the test GREATER_OR_EQUAL against the stored depth: only exits at or behind the
//   stored surface survive, which are all those whose surface can be lit. The depth is pushed back
//   by kDepthSlack (in NDC) so that rounding in the two rasterisations cannot reject a surface that
//   lies just before the exit; this can only keep extra fragments, never add a second one per pixel.
//   Exits beyond the far plane clamp to 1 (>= any stored depth): a volume cut by it still lights.
//   depthTested = 0: no depth test and z_clip = w - near (the infinite-far-plane projection): the near
//   plane clips as usual (an exit nearer than it has no stored surface before it), the far plane never.
// A light that can reach no stored point (volume_cull.comp's answer: its sphere against the world
// boxes of the G-buffer tiles its projection touches) collapses its proxy to a point outside the
// clip volume, so it costs no set-up and no fragment: a light hovering over a floor, hidden or off
// screen. The light itself reaches the fragment shader as flat values, not as an index, so that no
// fragment reads the light buffer.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#define VOLUME_TILES_ACCESS readonly
#include "volume_tiles.glsl"

const float kDepthSlack = 1.0 / 65536.0;

layout(location = 0) in vec3 inPosition;  // the unit proxy

layout(push_constant) uniform VolumePush { uint depthTested; } push;

layout(location = 0) flat out vec4 outSphere;  // the light's positionRadius
layout(location = 1) flat out vec4 outColour;  // ... and colorIntensity

void main() {
  vec4 sphere = lights.items[gl_InstanceIndex].positionRadius;
  outSphere = sphere;
  outColour = lights.items[gl_InstanceIndex].colorIntensity;
  if (volumeCull.lightReaches[gl_InstanceIndex] == 0u) {
    gl_Position = vec4(2.0, 2.0, 0.5, 1.0);  // x > w: outside the clip volume, whatever the depth clamp
    return;
  }
  gl_Position = frame.proj * frame.viewMatrix * vec4(sphere.xyz + 0.001 * inPosition, 1.0);
  if (push.depthTested != 0u) gl_Position.z += kDepthSlack * gl_Position.w;
  else gl_Position.z = gl_Position.w - frame.nearPlane;
}
