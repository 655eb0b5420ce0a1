// Internal: the broad phase's ray-box tests. A float slab test with the inverse direction computed
// once per ray, padded so that it never misses a box the exact segment meets, and the double test
// (rayBoxEntry) it falls back to for rays and scenes out of its range. docs/broad-phase.md, "Rays".
#pragma once

#include "build_item.hpp"
#include "fw/collision/aabb.hpp"
#include "fw/collision/ray.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace fw::collision::detail {

/// The ray's entry t into a box (not before 0), or +infinity when the segment [0, limit] misses it.
/// Float throughout: t = (plane - origin) * (1 / dir) per axis, three roundings of at most u = 2^-24
/// each, so the computed t is within 4u of the exact one; the entry is lowered and the exit raised by
/// kRelative (2^-20 = 16u) of their size, and by an absolute pad per axis of 2^-36 of the scene's
/// coordinates (divided by |dir|) that covers the rounding of the shapes' own ray casts, so a box
/// any exact hit lies in is never missed. A dir component of 0 gives 1 / dir = +inf: a plane the
/// origin is off gives -inf or +inf, and one it lies on 0 * inf = NaN, which every walk reads as
/// "no bound" (the ray lies in the closed slab).
struct FloatRay {
  F4 origin, inv, pad;  ///< lane 3 is 0 in all three
  static constexpr float kRelative = 0x1p-20f;
  static constexpr float kInf = std::numeric_limits<float>::infinity();

  /// The float test of `ray` in a scene whose bounds are `root`, or nullopt when it cannot hold it
  /// (a subnormal dir component, or coordinates beyond 2^125 whose differences could overflow).
  [[nodiscard]] static std::optional<FloatRay> make(const Ray& ray, const Aabb& root) {
    float scale = 0.0f;  // the largest coordinate magnitude of the scene and the origin
    for (int i = 0; i < 3; ++i)
      scale = std::max({scale, std::abs(root.min[i]), std::abs(root.max[i]), std::abs(ray.origin[i])});
    if (!(scale <= 0x1p125f)) return std::nullopt;
    FloatRay r{F4{ray.origin.x, ray.origin.y, ray.origin.z, 0.0f}, splat(0.0f), splat(0.0f)};
    for (int i = 0; i < 3; ++i) {
      const float d = ray.dir[i];
      if (d != 0.0f && std::abs(d) < std::numeric_limits<float>::min()) return std::nullopt;
      r.inv[i] = d == 0.0f ? kInf : 1.0f / d;  // -0 too: +inf, so near is the lower plane (WideRay)
      r.pad[i] = d == 0.0f ? 0.0f : 0x1p-36f * (scale + 1.0f) * std::abs(r.inv[i]);
    }
    return r;
  }

  /// Conservative entry t of the segment [0, limit] into `box`, or +infinity on a miss (NaN, formed
  /// only when a t is infinite, fails every comparison: a miss too).
  [[nodiscard]] float entry(const Aabb& box, float limit) const {
    const F4 lo{box.min.x, box.min.y, box.min.z, 0.0f}, hi{box.max.x, box.max.y, box.max.z, 0.0f};
    F4 tLo = -(origin - lo) * inv, tHi = (hi - origin) * inv;
    // 0 * inf (a zero dir component whose origin lies on that plane) is NaN: the ray is in the
    // closed slab there, so the plane constrains nothing.
    tLo = tLo == tLo ? tLo : -splat(kInf);
    tHi = tHi == tHi ? tHi : splat(kInf);
    const F4 near = vmin(tLo, tHi) - pad, far = vmax(tLo, tHi) + pad;
    float enter = std::max(std::max(near[0], near[1]), near[2]);
    float exit = std::min(std::min(far[0], far[1]), far[2]);
    enter -= std::abs(enter) * kRelative;
    exit += std::abs(exit) * kRelative;
    const bool hit = (enter <= exit) & (enter <= limit) & (exit >= 0.0f);
    return hit ? std::max(enter, 0.0f) : kInf;
  }
};

/// A float limit at least `t` (the walk keeps what the float test cannot tell from it).
inline float upperFloat(double t) {
  const float f = static_cast<float>(t);
  return static_cast<double>(f) >= t ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

/// rayBoxEntry (double, padded) in the float test's form: the entry, or +infinity on a miss.
struct DoubleRay {
  glm::dvec3 origin, dir;  ///< the ray in double

  [[nodiscard]] double entry(const Aabb& box, double limit) const {
    const auto t = rayBoxEntry(box, origin, dir, limit);
    return t ? *t : std::numeric_limits<double>::infinity();
  }
};

}  // namespace fw::collision::detail
