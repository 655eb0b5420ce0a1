// Where lighting.glsl's pointLightContribution is exactly 0, so that a shader may skip it without
// changing any sum (adding 0.0 is exact). Include after lighting.glsl (deferred_interface.glsl).

/// False only where the window is exactly 0: d >= 1.0001 R makes q = d / R > 1 even if the GPU's
/// division rounds (a few ulp), so 1 - q^4 < 0 and the clamped window is 0.
bool sphereMayReach(vec4 positionRadius, vec3 x) { return length(positionRadius.xyz - x) < 1.0001 * positionRadius.w; }

/// sphereMayReach of a light.
bool lightMayReach(PointLight light, vec3 x) { return sphereMayReach(light.positionRadius, x); }
