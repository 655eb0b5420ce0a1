// Embree 3 user geometry over our objects: bounds, intersect, occluded, collide.
#include "oracle/embree/embree_scene.hpp"

#include "fw/base/error.hpp"
#include "oracle/embree/reference_ray.hpp"
#include "oracle/embree/rtc.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

namespace oracle::embree {

using fw::collision::Collider;
using fw::collision::LeafPair;
using fw::collision::Ray;
using fw::collision::RayHit;

struct EmbreeScene::Impl {
  std::span<const Collider> objects;
  std::vector<std::uint32_t> primToObject;  // Embree primitive id -> object index
  std::vector<fw::collision::Aabb> bounds;  // per primitive, padded
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

namespace {

float padDown(float v) {
  const float p = std::nextafter(v - 1e-6f * (std::abs(v) + 1e-30f), -std::numeric_limits<float>::infinity());
  return std::isfinite(p) ? p : -std::numeric_limits<float>::max();
}
float padUp(float v) {
  const float p = std::nextafter(v + 1e-6f * (std::abs(v) + 1e-30f), std::numeric_limits<float>::infinity());
  return std::isfinite(p) ? p : std::numeric_limits<float>::max();
}

void boundsFn(const RTCBoundsFunctionArguments* args) {
  const auto* impl = static_cast<const EmbreeScene::Impl*>(args->geometryUserPtr);
  const fw::collision::Aabb& b = impl->bounds[args->primID];
  args->bounds_o->lower_x = b.min.x;
  args->bounds_o->lower_y = b.min.y;
  args->bounds_o->lower_z = b.min.z;
  args->bounds_o->upper_x = b.max.x;
  args->bounds_o->upper_y = b.max.y;
  args->bounds_o->upper_z = b.max.z;
}

void intersectFn(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || args->valid[0] == 0) return;
  const auto* impl = static_cast<const EmbreeScene::Impl*>(args->geometryUserPtr);
  auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const glm::dvec3 o(rh->ray.org_x, rh->ray.org_y, rh->ray.org_z);
  const glm::dvec3 d(rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z);
  const std::uint32_t object = impl->primToObject[args->primID];
  const auto t = referenceRaycast(impl->objects[object], o, d, rh->ray.tfar);
  if (!t || *t < rh->ray.tnear) return;
  if (!recordNearerHit(args, *t)) return;
  rh->hit.instID[0] = args->context->instID[0];
  rh->hit.u = rh->hit.v = 0.0f;
  rh->hit.Ng_x = rh->hit.Ng_y = 0.0f;
  rh->hit.Ng_z = 1.0f;
}

void occludedFn(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1 || args->valid[0] == 0) return;
  const auto* impl = static_cast<const EmbreeScene::Impl*>(args->geometryUserPtr);
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  const glm::dvec3 o(ray->org_x, ray->org_y, ray->org_z);
  const glm::dvec3 d(ray->dir_x, ray->dir_y, ray->dir_z);
  const auto t = referenceRaycast(impl->objects[impl->primToObject[args->primID]], o, d, ray->tfar);
  if (t && *t >= ray->tnear) ray->tfar = -std::numeric_limits<float>::infinity();
}

struct CollideState {
  std::mutex mutex;
  std::vector<LeafPair> pairs;
  const EmbreeScene::Impl* impl = nullptr;
};

void collideFn(void* user, RTCCollision* collisions, unsigned int count) {
  auto* state = static_cast<CollideState*>(user);
  std::lock_guard lock(state->mutex);
  for (unsigned int i = 0; i < count; ++i) {
    const std::uint32_t a = state->impl->primToObject[collisions[i].primID0];
    const std::uint32_t b = state->impl->primToObject[collisions[i].primID1];
    if (a != b) state->pairs.push_back({std::min(a, b), std::max(a, b)});
  }
}

}  // namespace

EmbreeScene::EmbreeScene(std::span<const Collider> objects) : impl_(std::make_unique<Impl>()) {
  impl_->objects = objects;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    fw::collision::validate(objects[i]);
    const fw::collision::Aabb b = fw::collision::worldBounds(objects[i]);
    if (b.isEmpty()) continue;
    impl_->primToObject.push_back(static_cast<std::uint32_t>(i));
    impl_->bounds.push_back(
        {{padDown(b.min.x), padDown(b.min.y), padDown(b.min.z)}, {padUp(b.max.x), padUp(b.max.y), padUp(b.max.z)}});
  }
  impl_->device = rtcNewDevice(nullptr);
  if (impl_->device == nullptr) throw fw::Error("Embree: rtcNewDevice failed");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned int>(impl_->primToObject.size()));
  rtcSetGeometryUserData(geometry, impl_.get());
  rtcSetGeometryBoundsFunction(geometry, boundsFn, impl_.get());
  rtcSetGeometryIntersectFunction(geometry, intersectFn);
  rtcSetGeometryOccludedFunction(geometry, occludedFn);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  checkDevice(impl_->device, "building the scene");
}

EmbreeScene::~EmbreeScene() = default;

std::vector<LeafPair> EmbreeScene::candidatePairs() const {
  CollideState state;
  state.impl = impl_.get();
  if (impl_->primToObject.size() >= 2) {
    rtcCollide(impl_->scene, impl_->scene, collideFn, &state);
    checkDevice(impl_->device, "rtcCollide");
  }
  std::sort(state.pairs.begin(), state.pairs.end());
  state.pairs.erase(std::unique(state.pairs.begin(), state.pairs.end()), state.pairs.end());
  return std::move(state.pairs);
}

std::optional<RayHit> EmbreeScene::firstHit(const Ray& ray) const {
  fw::collision::validate(ray);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = toRtcRayHit(ray);
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  // The float tfar is only for Embree's pruning: report the reference t in double.
  const std::uint32_t object = impl_->primToObject[rh.hit.primID];
  const auto t = referenceRaycast(impl_->objects[object], glm::dvec3(ray.origin), glm::dvec3(ray.dir), ray.tmax);
  return RayHit{object, t ? *t : static_cast<double>(rh.ray.tfar)};
}

bool EmbreeScene::occluded(const Ray& ray) const {
  fw::collision::validate(ray);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = toRtcRay(ray);
  rtcOccluded1(impl_->scene, &context, &r);
  return r.tfar < 0.0f;
}

}  // namespace oracle::embree
