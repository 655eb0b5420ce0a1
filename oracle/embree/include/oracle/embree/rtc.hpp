// oracle::embree: the small Embree 3 glue shared by the oracle and the benchmarks' Embree peer —
// device error checks, fw::collision::Ray -> RTCRay / RTCRayHit (t in [0, tmax], every mask bit), and
// the nearest-hit rule of the intersect callbacks.
#pragma once

#include "fw/base/error.hpp"
#include "fw/collision/ray.hpp"

#include <embree3/rtcore.h>

#include <string>

namespace oracle::embree {

/// Throws fw::Error naming `what` when the device holds an error.
inline void checkDevice(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw fw::Error(std::string("Embree: ") + what + " failed (RTCError " + std::to_string(e) + ")");
}

/// The ray for rtcOccluded1: origin, direction, [0, tmax], all masks.
[[nodiscard]] inline RTCRay toRtcRay(const fw::collision::Ray& ray) {
  RTCRay r{};
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.dir.x;
  r.dir_y = ray.dir.y;
  r.dir_z = ray.dir.z;
  r.tnear = 0.0f;
  r.tfar = ray.tmax;
  r.mask = 0xFFFFFFFFu;
  return r;
}

/// The ray and an empty hit record for rtcIntersect1.
[[nodiscard]] inline RTCRayHit toRtcRayHit(const fw::collision::Ray& ray) {
  RTCRayHit rh{};
  rh.ray = toRtcRay(ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

/// In a user geometry's intersect callback: records a hit at `t` on the primitive of `args` unless
/// the ray already holds a nearer one, or an equally near one (in float) of a smaller primitive id
/// (ties keep the smaller object index, as BroadPhase::closestHit does). True when recorded.
inline bool recordNearerHit(const RTCIntersectFunctionNArguments* args, double t) {
  auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const float tf = static_cast<float>(t);
  if (tf > rh->ray.tfar) return false;
  if (tf == rh->ray.tfar && rh->hit.geomID != RTC_INVALID_GEOMETRY_ID && rh->hit.primID < args->primID) return false;
  rh->ray.tfar = tf;
  rh->hit.geomID = args->geomID;
  rh->hit.primID = args->primID;
  return true;
}

}  // namespace oracle::embree
