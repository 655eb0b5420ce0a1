#version 450
// `deferred-volumes`: one instance per light (gl_InstanceIndex indexes the light buffer) of a unit
// sphere proxy whose inscribed radius is >= 1, scaled by the light's radius: the proxy covers the
// whole light sphere. The pipeline draws back faces only (front faces culled) with no depth test, so
// each pixel whose camera ray leaves the proxy in front of the near plane gets exactly one fragment
// (a convex proxy is left exactly once), wherever the camera is, inside the volume included; and
// every surface point inside the light sphere lies before that exit point along its ray.
// Note: z_clip = w - near is the infinite-far-plane projection: the near plane (w = near) clips as
// usual (an exit nearer than it has no stored surface before it), the far plane never does, so a
// volume cut by the far plane still shades the surfaces in front of it.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"

layout(location = 0) in vec3 inPosition;  // the unit proxy

layout(location = 0) flat out uint outLight;

void main() {
  vec4 sphere = lights.items[gl_InstanceIndex].positionRadius;
  gl_Position = frame.proj * frame.viewMatrix * vec4(sphere.xyz + sphere.w * inPosition, 1.0);
  gl_Position.z = gl_Position.w - frame.nearPlane;
  outLight = uint(gl_InstanceIndex);
}
