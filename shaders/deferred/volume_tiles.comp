#version 450
// `deferred-volumes`, before the proxies: one thread per 16x16-pixel tile of the G-buffer reduces the
// world box of its covered pixels' stored positions into the volume tiles (volume_tiles.glsl), which
// light_volume.vert tests each light against. A thread walks its own tile's pixels: no shared memory,
// no atomics, no barrier (a tile of the image's last row or column has fewer pixels).
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "volume_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = 0) uniform sampler2D gPosition;

void main() {
  uvec2 tile = gl_GlobalInvocationID.xy;
  uvec2 grid = volumeTileGrid();
  if (tile.x >= grid.x || tile.y >= grid.y) return;
  uvec2 origin = tile * kVolumeTileSize;
  uvec2 end = min(origin + kVolumeTileSize, uvec2(frame.width, frame.height));
  vec3 lo = vec3(1.0 / 0.0), hi = vec3(-1.0 / 0.0);
  float covered = 0.0;
  for (uint y = origin.y; y < end.y; ++y) {
    for (uint x = origin.x; x < end.x; ++x) {
      vec4 s = texelFetch(gPosition, ivec2(x, y), 0);
      if (s.w != 0.0) {
        lo = min(lo, s.xyz);
        hi = max(hi, s.xyz);
        covered = 1.0;
      }
    }
  }
  uint index = 2u * (tile.y * grid.x + tile.x);
  volumeTiles.boxes[index] = vec4(lo, covered);
  volumeTiles.boxes[index + 1u] = vec4(hi, 0.0);
}
