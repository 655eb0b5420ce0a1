// The pixels a point light can light: the rectangle its sphere can project onto, shared by the
// light culls that walk screen tiles per light (volume_tiles.glsl, cluster_cull.glsl). Include after
// deferred_interface.glsl (frame).
#ifndef TESTBED_LIGHT_RECT_GLSL
#define TESTBED_LIGHT_RECT_GLSL

#include "light_reach.glsl"  // the pads

/// The pixel rectangle [lo, hi) that holds the pixel of every stored point the light (c, R) can
/// light (|s - c| < 1.0001 R, light_reach.glsl); false if it is wholly off screen. The argument, for
/// a lit stored point s' of pixel p: p's centre is the projection of the exact surface point s,
/// which lies within rho = 1.0001 R + 2^-9 (max|c_i| + R) of c (s' rounds s as the G-buffer stores
/// it, an error of at most sqrt(3) 2^-11 max|s'_i|, and |s'_i| <= |c_i| + 1.0001 R). Where all
/// eight corners of the box [c - rho, c + rho] are in front of the camera (clip w > 0), the
/// rectangle of their projections holds the projection of that box, hence p's centre; the
/// rectangle returned is that one grown by a pixel on every side (the projection's own rounding).
/// Where a corner is not in front of the camera, it is the whole image.
bool lightPixelRect(vec4 sphere, out vec2 lo, out vec2 hi) {
  vec3 c = sphere.xyz;
  float R = sphere.w;
  vec3 absC = abs(c);
  float rho = 1.0001 * R + kStoragePad * (max(absC.x, max(absC.y, absC.z)) + R);

  mat4 m = frame.proj * frame.viewMatrix;
  vec4 centre = m * vec4(c, 1.0);
  vec2 size = vec2(frame.width, frame.height);
  lo = vec2(0.0);
  hi = size;
  bool inFront = true;
  vec2 ndcLo = vec2(1.0 / 0.0), ndcHi = vec2(-1.0 / 0.0);
  for (int k = 0; k < 8; ++k) {
    vec3 corner = vec3((k & 1) != 0 ? rho : -rho, (k & 2) != 0 ? rho : -rho, (k & 4) != 0 ? rho : -rho);
    vec4 clip = centre + m[0] * corner.x + m[1] * corner.y + m[2] * corner.z;
    inFront = inFront && clip.w > 0.0;
    vec2 ndc = clip.xy / clip.w;
    ndcLo = min(ndcLo, ndc);
    ndcHi = max(ndcHi, ndc);
  }
  // A NaN or overflowing projection (a corner barely in front of the camera, huge coordinates)
  // fails these comparisons too: then the whole image.
  bool finite = all(lessThan(abs(ndcLo), vec2(1e30))) && all(lessThan(abs(ndcHi), vec2(1e30)));
  if (inFront && finite) {
    // The viewport maps NDC [-1, 1] to [0, width] and [0, height]; clamped to the image before the
    // callers convert to integers.
    lo = clamp((ndcLo * 0.5 + 0.5) * size - 1.0, vec2(0.0), size);
    hi = clamp((ndcHi * 0.5 + 0.5) * size + 1.0, vec2(0.0), size);
    if (any(greaterThanEqual(lo, hi))) return false;  // wholly off screen
  }
  return true;
}

#endif  // TESTBED_LIGHT_RECT_GLSL
