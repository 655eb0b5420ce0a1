// position_view.glsl — how the position view maps a world position to a colour (forward and every
// deferred mode; the CPU reference oracle/cpu_shading implements the same mapping on its own).
//
// Clamping world xyz to [0, 1] shows only the corner of a scene between 0 and 1 metre. Instead each
// axis is mapped over the scene's bounds [lo, hi] (fw::scene::sceneBounds: the world AABB of every
// instance's mesh vertices, computed once from the scene and passed in the frame uniforms as
// boundsMin / boundsMax):
//   colour_k = (p_k - lo_k) / (hi_k - lo_k)      for each axis k = x, y, z (red, green, blue)
//   colour_k = 0.5                               where hi_k == lo_k (a scene flat on that axis)
// so red grows toward +X, green toward +Y (up), blue toward +Z, 0 at the scene's minimum face and 1
// at its maximum. The value is data: written linear to the UNORM target, round(255 * clamp(colour,
// 0, 1)) (an instance moved outside the bounds after they were computed shows clamped colours).
#ifndef TESTBED_POSITION_VIEW_GLSL
#define TESTBED_POSITION_VIEW_GLSL

/// The position view's colour of world point p over the bounds [lo, hi] (see above).
vec3 positionViewColor(vec3 p, vec3 lo, vec3 hi) {
  vec3 extent = hi - lo;
  // mix with a bvec selects (no arithmetic), so a flat axis's 0 / 0 never reaches the result.
  return mix(vec3(0.5), (p - lo) / extent, greaterThan(extent, vec3(0.0)));
}

#endif
