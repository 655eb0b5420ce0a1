// Where lighting.glsl's pointLightContribution is exactly 0, so that a shader may skip it without
// changing any sum (adding 0.0 is exact), and the pads the light culls (tile_cull.glsl,
// volume_tiles.glsl) widen their tests by. Include after lighting.glsl (deferred_interface.glsl).
#ifndef TESTBED_LIGHT_REACH_GLSL
#define TESTBED_LIGHT_REACH_GLSL

/// 2^-9 of a point's largest |coordinate|: twice the half-float rounding bound sqrt(3) 2^-11 max|s_i|
/// of a position the G-buffer stores.
const float kStoragePad = 1.0 / 512.0;
/// 2^-16 (|c| + R): far above the few-ulp rounding of a cull test's own float arithmetic.
const float kArithmeticPad = 1.0 / 65536.0;

/// False only where the window is exactly 0: d >= 1.0001 R makes q = d / R > 1 even if the GPU's
/// division rounds (a few ulp), so 1 - q^4 < 0 and the clamped window is 0.
bool sphereMayReach(vec4 positionRadius, vec3 x) { return length(positionRadius.xyz - x) < 1.0001 * positionRadius.w; }

/// sphereMayReach of a light.
bool lightMayReach(PointLight light, vec3 x) { return sphereMayReach(light.positionRadius, x); }

/// The distance from `c` to the box [lo, hi] (0 inside): to its nearest point clamp(c, lo, hi). The
/// culls compare it with a padded reach.
float distanceToBox(vec3 c, vec3 lo, vec3 hi) { return length(c - clamp(c, lo, hi)); }

#endif  // TESTBED_LIGHT_REACH_GLSL
