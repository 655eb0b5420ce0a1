#version 450
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#define VOLUME_TILES_ACCESS readonly
#include "volume_tiles.glsl"
const float kDepthSlack = 1.0 / 65536.0;
#ifndef SIDES
#define SIDES 8
#endif
layout(push_constant) uniform VolumePush { uint depthTested; } push;
layout(location = 0) flat out vec4 outSphere;
layout(location = 1) flat out vec4 outColour;
void main() {
  vec4 sphere = lights.items[gl_InstanceIndex].positionRadius;
  outSphere = sphere;
  outColour = lights.items[gl_InstanceIndex].colorIntensity;
  if (volumeCull.lightReaches[gl_InstanceIndex] == 0u) { gl_Position = vec4(2.0, 2.0, 0.5, 1.0); return; }
  int t = gl_VertexIndex / 3, j = gl_VertexIndex - 3 * t;
  int k = j == 0 ? 0 : t + j;
  const float kPi = 3.14159265;
  float angle = 2.0 * kPi * float(k) / float(SIDES);
  vec3 absC = abs(sphere.xyz);
  float rho = 1.0001 * sphere.w + kStoragePad * (max(absC.x, max(absC.y, absC.z)) + sphere.w);
  vec3 cv = (frame.viewMatrix * vec4(sphere.xyz, 1.0)).xyz;
  float d = length(cv);
  vec4 farClip = frame.proj * vec4(cv.xy, cv.z - rho, 1.0);
  if (d <= 1.05 * rho + 2.0 * frame.nearPlane || farClip.w <= 0.0) {
    float R = 1.5 / cos(kPi / float(SIDES));
    gl_Position = vec4(R * cos(angle), R * sin(angle), 1.0, 1.0);
    return;
  }
  vec3 a = cv / d;
  vec3 u = normalize(cross(a, abs(a.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(a, u);
  float R = rho * d / sqrt(d * d - rho * rho) / cos(kPi / float(SIDES)) * 1.001;
  vec3 p = cv + R * (cos(angle) * u + sin(angle) * v);
  gl_Position = frame.proj * vec4(p, 1.0);
  if (push.depthTested != 0u) gl_Position.z = (farClip.z / farClip.w + kDepthSlack) * gl_Position.w;
  else gl_Position.z = 0.5 * gl_Position.w;
}
