#version 450
// `deferred-volumes`, after volume_tiles.comp: one thread per light writes whether the light can
// reach a stored point (volume_tiles.glsl, lightReachesAStoredPoint: its sphere against the world
// boxes of the G-buffer tiles its projection touches). light_volume.vert reads the answer, so that
// the test runs once per light, not once per proxy vertex.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "volume_tiles.glsl"

layout(local_size_x = 64) in;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < lights.count) volumeCull.lightReaches[i] = lightReachesAStoredPoint(lights.items[i].positionRadius) ? 1u : 0u;
}
