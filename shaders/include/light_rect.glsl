// The pixels a point light can light: the rectangle its sphere can project onto, shared by the
// light culls that walk screen tiles per light (volume_tiles.glsl, cluster_cull.glsl). Include after
// deferred_interface.glsl (frame).
#ifndef TESTBED_LIGHT_RECT_GLSL
#define TESTBED_LIGHT_RECT_GLSL

#include "light_reach.glsl"  // the pads

/// The pixel rectangle [lo, hi) that holds the pixel of every stored point the light (c, R) can
/// light (|s - c| < 1.0001 R, light_reach.glsl); false if there is none. The argument, for a lit
/// stored point s' of pixel p: p's centre is the projection of the exact surface point s, which lies
/// within rho = 1.0001 R + 2^-9 (max|c_i| + R) of c (s' rounds s as the G-buffer stores it, an error
/// of at most sqrt(3) 2^-11 max|s'_i|, and |s'_i| <= |c_i| + 1.0001 R), so in the box
/// [c - rho, c + rho], and in front of the camera by at least the near plane (clip w >= near: the
/// G-buffer draws without depth clamp, so only points with z_clip in [0, w] are rasterised). The part
/// of the box with w >= near / 2 (a margin of half the near plane for the rounding) is a convex
/// polytope whose vertices are the box's corners there and the points where its edges cross
/// w = near / 2 (clip coordinates are linear in the world position, so those points interpolate the
/// corners' clip coordinates); the rectangle of their projections holds the projection of that part,
/// hence p's centre, and is returned grown by a pixel on every side (the projection's own rounding).
/// A light whose box lies wholly behind w = near / 2 lights no stored point.
bool lightPixelRect(vec4 sphere, out vec2 lo, out vec2 hi) {
  vec3 c = sphere.xyz;
  float R = sphere.w;
  vec3 absC = abs(c);
  float rho = 1.0001 * R + kStoragePad * (max(absC.x, max(absC.y, absC.z)) + R);
  float wMin = 0.5 * frame.nearPlane;

  mat4 m = frame.proj * frame.viewMatrix;
  vec4 centre = m * vec4(c, 1.0);
  vec4 clips[8];
  for (int k = 0; k < 8; ++k) {
    vec3 corner = vec3((k & 1) != 0 ? rho : -rho, (k & 2) != 0 ? rho : -rho, (k & 4) != 0 ? rho : -rho);
    clips[k] = centre + m[0] * corner.x + m[1] * corner.y + m[2] * corner.z;
  }
  vec2 ndcLo = vec2(1.0 / 0.0), ndcHi = vec2(-1.0 / 0.0);
  bool inFront = false;  // a corner has w >= near / 2 (every crossing edge has one)
  for (int k = 0; k < 8; ++k) {
    if (clips[k].w >= wMin) {
      vec2 ndc = clips[k].xy / clips[k].w;
      ndcLo = min(ndcLo, ndc);
      ndcHi = max(ndcHi, ndc);
      inFront = true;
    }
    for (int bit = 1; bit < 8; bit <<= 1) {  // the box's three edges from corner k to a higher corner
      int n = k ^ bit;
      if (n < k || (clips[k].w >= wMin) == (clips[n].w >= wMin)) continue;
      vec4 crossing = mix(clips[k], clips[n], (wMin - clips[k].w) / (clips[n].w - clips[k].w));
      vec2 ndc = crossing.xy / wMin;
      ndcLo = min(ndcLo, ndc);
      ndcHi = max(ndcHi, ndc);
    }
  }
  if (!inFront) return false;  // wholly behind w = near / 2
  vec2 size = vec2(frame.width, frame.height);
  lo = vec2(0.0);
  hi = size;
  // A NaN or overflowing projection (huge coordinates) fails these comparisons: then the whole image.
  bool finite = all(lessThan(abs(ndcLo), vec2(1e30))) && all(lessThan(abs(ndcHi), vec2(1e30)));
  if (finite) {
    // The viewport maps NDC [-1, 1] to [0, width] and [0, height]; clamped to the image before the
    // callers convert to integers.
    lo = clamp((ndcLo * 0.5 + 0.5) * size - 1.0, vec2(0.0), size);
    hi = clamp((ndcHi * 0.5 + 0.5) * size + 1.0, vec2(0.0), size);
    if (any(greaterThanEqual(lo, hi))) return false;  // wholly off screen
  }
  return true;
}

#endif  // TESTBED_LIGHT_RECT_GLSL
