#include "broad_peers.hpp"

#include "fw/base/error.hpp"
#include "oracle/embree/rtc.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <embree3/rtcore.h>

#if BENCH_HAVE_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <limits>
#include <mutex>
#include <string>

namespace bench {

using fw::collision::Aabb;
using fw::collision::Collider;
using fw::collision::LeafPair;

void Placement::update(std::span<const Collider> objects, int threads) {
  bounds.resize(objects.size());
  world.resize(objects.size());
  placed.resize(objects.size());
  const auto place = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      world[i] = glm::dmat4(objects[i].world);
      placed[i] = fw::collision::PlacedCollider::place(objects[i], world[i], bounds[i]);
    }
  };
#if BENCH_HAVE_TBB
  if (threads != 1) {
    tbb::task_arena arena(threads <= 0 ? tbb::task_arena::automatic : threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, objects.size(), 4096),
                        [&](const tbb::blocked_range<std::size_t>& r) { place(r.begin(), r.end()); });
    });
    return;
  }
#endif
  place(0, objects.size());
}

const std::vector<LeafPair>& Placement::filter(std::span<const LeafPair> candidates, int threads) {
  batch_.clear();
  for (const LeafPair& p : candidates) batch_.push_back({&placed[p.a], &placed[p.b]});
  if (capacity_ < candidates.size()) {
    verdicts_ = std::make_unique<bool[]>(candidates.size());
    capacity_ = candidates.size();
  }
  const std::span<bool> verdicts(verdicts_.get(), candidates.size());
  const auto test = [&](std::size_t from, std::size_t to) {
    fw::collision::collideBatch(std::span<const fw::collision::PlacedPair>(batch_).subspan(from, to - from),
                                verdicts.subspan(from, to - from));
  };
#if BENCH_HAVE_TBB
  if (threads != 1) {  // chunks as ours' narrow phase runs them (BroadPhase's threads)
    tbb::task_arena arena(threads <= 0 ? tbb::task_arena::automatic : threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 1 << 14),
                        [&](const tbb::blocked_range<std::size_t>& r) { test(r.begin(), r.end()); });
    });
  } else {
    test(0, candidates.size());
  }
#else
  (void)threads;
  test(0, candidates.size());
#endif
  kept_.clear();
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (verdicts_[k]) kept_.push_back(candidates[k]);
  return kept_;
}

std::vector<LeafPair> bruteForcePairs(std::span<const Collider> objects, Placement& placement) {
  placement.update(objects);
  std::vector<LeafPair> candidates;
  const auto n = static_cast<std::uint32_t>(objects.size());
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t b = a + 1; b < n; ++b)
      if (placement.bounds[a].overlaps(placement.bounds[b])) candidates.push_back({a, b});
  return placement.filter(candidates);
}

// ------------------------------------------------------------------------------------------ Bullet

namespace {

btVector3 bt(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

struct BulletDbvt::State {
  std::span<const Collider> objects;
  Placement placement;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  std::vector<btBroadphaseProxy*> proxies;
  std::vector<LeafPair> candidates;
};

BulletDbvt::BulletDbvt(std::span<const Collider> objects) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.objects = objects;
  s.placement.update(objects);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Aabb& b = s.placement.bounds[i];
    // The object index travels as the proxy's client pointer.
    s.proxies.push_back(s.broadphase.createProxy(
        bt(b.min), bt(b.max), BOX_SHAPE_PROXYTYPE, reinterpret_cast<void*>(static_cast<std::uintptr_t>(i)),
        btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter, &s.dispatcher));
  }
}

BulletDbvt::~BulletDbvt() {
  // The pairs first, in one pass: destroyProxy scans the whole pair cache for each proxy, which is
  // quadratic (minutes at 10^6 proxies) while pairs are left.
  struct RemoveEvery : btOverlapCallback {
    bool processOverlap(btBroadphasePair&) override { return true; }
  } every;
  state_->broadphase.getOverlappingPairCache()->processAllOverlappingPairs(&every, &state_->dispatcher);
  for (btBroadphaseProxy* p : state_->proxies) state_->broadphase.destroyProxy(p, &state_->dispatcher);
}

const std::vector<LeafPair>& BulletDbvt::frame() {
  State& s = *state_;
  s.placement.update(s.objects);
  for (std::size_t i = 0; i < s.proxies.size(); ++i)
    s.broadphase.setAabb(s.proxies[i], bt(s.placement.bounds[i].min), bt(s.placement.bounds[i].max), &s.dispatcher);
  s.broadphase.calculateOverlappingPairs(&s.dispatcher);
  const btBroadphasePairArray& cache = s.broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  s.candidates.clear();
  for (int k = 0; k < cache.size(); ++k) {
    auto a = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(cache[k].m_pProxy0->m_clientObject));
    auto b = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(cache[k].m_pProxy1->m_clientObject));
    if (a > b) std::swap(a, b);
    if (s.placement.bounds[a].overlaps(s.placement.bounds[b])) s.candidates.push_back({a, b});
  }
  return s.placement.filter(s.candidates);
}

// ------------------------------------------------------------------------------------------ Embree

struct EmbreeBroad::State {
  std::span<const Collider> objects;
  Placement placement;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCGeometry geometry = nullptr;
  std::vector<LeafPair> candidates;
  int threads = 1;
  std::mutex mutex;  // guards candidates when threads != 1

  ~State() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

namespace {

using oracle::embree::checkDevice;

void boundsFn(const RTCBoundsFunctionArguments* args) {
  const auto* s = static_cast<const EmbreeBroad::State*>(args->geometryUserPtr);
  const Aabb& b = s->placement.bounds[args->primID];
  *args->bounds_o = RTCBounds{b.min.x, b.min.y, b.min.z, 0.0f, b.max.x, b.max.y, b.max.z, 0.0f};
}

void intersectFn(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || args->valid[0] == 0) return;
  const auto* s = static_cast<const EmbreeBroad::State*>(args->geometryUserPtr);
  auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  fw::collision::Ray ray;
  ray.origin = {rh->ray.org_x, rh->ray.org_y, rh->ray.org_z};
  ray.dir = {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z};
  ray.tmax = rh->ray.tfar;
  const auto t = fw::collision::raycast(s->objects[args->primID], s->placement.world[args->primID], ray);
  if (!t) return;
  (void)oracle::embree::recordNearerHit(args, *t);
}

void collideFn(void* user, RTCCollision* collisions, unsigned int count) {
  auto* s = static_cast<EmbreeBroad::State*>(user);
  // A device of several threads calls this from several threads at once: one lock per batch.
  std::unique_lock<std::mutex> lock(s->mutex, std::defer_lock);
  if (s->threads != 1) lock.lock();
  for (unsigned int i = 0; i < count; ++i) {
    // Colliding a scene with itself, Embree reports every pair in both orders (and each primitive
    // with itself): keep one order. (Were a pair ever reported in one order only, the per-frame
    // pair count check would say so.)
    const std::uint32_t a = collisions[i].primID0, b = collisions[i].primID1;
    if (a < b) s->candidates.push_back({a, b});
  }
}

}  // namespace

EmbreeBroad::EmbreeBroad(std::span<const Collider> objects, bool refit, int threads)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.objects = objects;
  s.threads = threads;
  s.placement.update(objects, threads);
  // One thread, like ours and Bullet's, unless the many-cores rows ask for more: the times compare
  // algorithms, not the core count.
  const std::string config = "threads=" + std::to_string(threads);
  s.device = rtcNewDevice(config.c_str());
  if (s.device == nullptr) throw fw::Error("Embree: rtcNewDevice failed");
  s.scene = rtcNewScene(s.device);
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_LOW);
  s.geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryBuildQuality(s.geometry, refit ? RTC_BUILD_QUALITY_REFIT : RTC_BUILD_QUALITY_LOW);
  rtcSetGeometryUserPrimitiveCount(s.geometry, static_cast<unsigned int>(objects.size()));
  rtcSetGeometryUserData(s.geometry, &s);
  rtcSetGeometryBoundsFunction(s.geometry, boundsFn, &s);
  rtcSetGeometryIntersectFunction(s.geometry, intersectFn);
  rtcCommitGeometry(s.geometry);
  rtcAttachGeometry(s.scene, s.geometry);
  rtcReleaseGeometry(s.geometry);  // the scene keeps it
  rtcCommitScene(s.scene);
  checkDevice(s.device, "building the scene");
}

EmbreeBroad::~EmbreeBroad() = default;

const std::vector<LeafPair>& EmbreeBroad::frame() {
  State& s = *state_;
  s.placement.update(s.objects, s.threads);
  rtcCommitGeometry(s.geometry);
  rtcCommitScene(s.scene);
  s.candidates.clear();
  if (s.objects.size() >= 2) rtcCollide(s.scene, s.scene, collideFn, &s);
  checkDevice(s.device, "rtcCollide");
  return s.placement.filter(s.candidates, s.threads);
}

std::optional<fw::collision::RayHit> EmbreeBroad::closestHit(const fw::collision::Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = oracle::embree::toRtcRayHit(ray);
  rtcIntersect1(state_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return fw::collision::RayHit{rh.hit.primID, static_cast<double>(rh.ray.tfar)};
}

}  // namespace bench
