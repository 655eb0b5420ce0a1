// bench_world: one frame of the collision step, fw::world::World::step() (with the movers'
// setWorld calls), against Bullet's btCollisionWorld::performDiscreteCollisionDetection on the
// same scene: N statics (fw::cases::randomScene, an object overlapping about two others) and M
// movers (small objects spread over the same cube, each on a smooth periodic path). Bullet gets
// each object as a btBoxShape of its (slightly padded) world bounds, statics in the static filter
// group, its forced update of every AABB off, and as near callback the same exact filter as ours
// (fw::collision::collides on the placed colliders), so the two must report the same pairs: every
// frame of the check pass compares them pair for pair (a difference exits 1).
//
// Output: the median, 10th and 90th percentile frame time of each peer over --frames frames
// (after --warmup untimed ones). --rss-only N builds a world of N colliders (a hundredth movers),
// steps it --frames times, prints how much the world grew the resident set and exits (run it under
// /usr/bin/time -v for the peak RSS, which also holds the bench's own scene copies).
#include "bench_common.hpp"

#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/placed.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>
#include <utility>

namespace {

using fw::collision::Collider;
using fw::world::InstanceId;
using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

/// The benchmark's scene: statics first (ids 0 .. statics - 1), then the movers with their paths.
struct StepScene {
  std::vector<Collider> objects;  // every object at its place in frame 0 (movers: path start)
  std::size_t statics = 0;
  std::vector<glm::vec3> phase;  // by mover: the phases of its path
  std::vector<glm::mat4> base;   // by mover: its world matrix before the path's offset

  /// Mover k's world matrix in frame f: a smooth closed path of amplitude 0.5 (small motion).
  [[nodiscard]] glm::mat4 moverWorld(std::size_t k, std::size_t f) const {
    const float t = 0.05f * static_cast<float>(f);
    const glm::vec3 d = 0.5f * glm::vec3(std::sin(t + phase[k].x), std::sin(t + phase[k].y), std::sin(t + phase[k].z));
    return glm::translate(glm::mat4(1.0f), d) * base[k];
  }
};

StepScene makeStepScene(std::size_t statics, std::size_t movers, std::uint64_t seed) {
  StepScene s;
  s.objects = fw::cases::randomScene(statics, seed);
  s.statics = statics;
  const double half = 0.5 * std::cbrt(static_cast<double>(std::max<std::size_t>(statics, 1)) * 4.0);
  fw::cases::RandomSource draw(seed + 1, fw::cases::RandomSource::Resolution::Bits53);
  for (Collider& c : fw::cases::randomScene(movers, seed + 2)) {
    const glm::vec3 at(draw.uniform(-half, half), draw.uniform(-half, half), draw.uniform(-half, half));
    const glm::vec3 local(c.world[3]);
    c.world[3] = glm::vec4(0, 0, 0, 1);
    c.world = glm::translate(glm::mat4(1.0f), at + 0.1f * local) * c.world;  // keep it small and near `at`
    s.base.push_back(c.world);
    s.phase.emplace_back(draw.uniform(0, 6.28), draw.uniform(0, 6.28), draw.uniform(0, 6.28));
    s.objects.push_back(std::move(c));
  }
  for (std::size_t k = 0; k < movers; ++k) s.objects[statics + k].world = s.moverWorld(k, 0);
  return s;
}

/// The scene as a fw::scene::Scene: one model per object (its collider at identity), one instance each.
fw::scene::Scene asScene(const StepScene& s) {
  fw::scene::Scene scene;
  fw::scene::Technique technique;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    fw::scene::Model model;
    model.id = std::to_string(i);
    model.collider = fw::scene::ModelCollider{s.objects[i]};
    model.collider->shape.world = glm::mat4(1.0f);
    fw::scene::Instance instance;
    instance.id = model.id;
    instance.model = model.id;
    instance.world = s.objects[i].world;
    instance.role = i < s.statics ? fw::scene::InstanceRole::Static : fw::scene::InstanceRole::Mover;
    scene.models.push_back(std::move(model));
    technique.instances.push_back(std::move(instance));
  }
  scene.techniques.push_back(std::move(technique));
  return scene;
}

/// Ours: the movers' setWorld, then step(); returns the contact pairs.
struct Ours {
  explicit Ours(const StepScene& s) : scene(&s), world(asScene(s)) {}
  const StepScene* scene;
  fw::world::World world;
  Pairs frame(std::size_t f) {
    for (std::size_t k = 0; k < scene->base.size(); ++k) {
      world.setWorld(static_cast<InstanceId>(scene->statics + k), scene->moverWorld(k, f));
    }
    const fw::world::StepResult r = world.step();  // the events are part of the frame
    Pairs out;
    for (const auto& c : world.contacts()) out.emplace_back(c.a, c.b);
    (void)r.begin.size();
    return out;
  }
};

btVector3 bt(const glm::vec3& v) { return {v.x, v.y, v.z}; }

/// Bullet: a btCollisionWorld of boxes of the world bounds; the near callback runs our exact filter.
class Bullet {
 public:
  explicit Bullet(const StepScene& s) : scene_(&s) {
    collisionWorld_.setForceUpdateAllAabbs(false);
    dispatcher_.setNearCallback(&Bullet::nearCallback);
    placed_.resize(s.objects.size());
    objects_.resize(s.objects.size());
    shapes_.resize(s.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const fw::collision::Aabb b = place(i, s.objects[i]);
      const glm::vec3 pad = 1e-3f * (b.max - b.min) + 1e-4f;  // Bullet's box holds ours after its own rounding
      // Note: btBoxShape's constructor shrinks small boxes (its "safe margin"); with a zero margin
      // and the half extents set afterwards, its AABB is exactly the box.
      shapes_[i] = std::make_unique<btBoxShape>(bt(0.5f * (b.max - b.min) + pad));
      shapes_[i]->setMargin(0.0f);
      shapes_[i]->setImplicitShapeDimensions(bt(0.5f * (b.max - b.min) + pad));
      objects_[i] = std::make_unique<btCollisionObject>();
      objects_[i]->setCollisionShape(shapes_[i].get());
      objects_[i]->setUserIndex(static_cast<int>(i));
      objects_[i]->setUserPointer(this);
      objects_[i]->getWorldTransform().setOrigin(bt(0.5f * (b.min + b.max)));
      if (i < s.statics) {
        objects_[i]->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
        objects_[i]->setActivationState(ISLAND_SLEEPING);  // updateAabbs skips it (statics do not move)
        collisionWorld_.addCollisionObject(objects_[i].get(), btBroadphaseProxy::StaticFilter,
                                           btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
      } else {
        collisionWorld_.addCollisionObject(objects_[i].get(), btBroadphaseProxy::DefaultFilter,
                                           btBroadphaseProxy::AllFilter);
      }
    }
  }

  Pairs frame(std::size_t f) {
    for (std::size_t k = 0; k < scene_->base.size(); ++k) {
      const std::size_t i = scene_->statics + k;
      Collider c = scene_->objects[i];
      c.world = scene_->moverWorld(k, f);
      const fw::collision::Aabb b = place(i, c);
      objects_[i]->getWorldTransform().setOrigin(bt(0.5f * (b.min + b.max)));
    }
    found_.clear();
    collisionWorld_.performDiscreteCollisionDetection();
    std::sort(found_.begin(), found_.end());
    return found_;
  }

 private:
  fw::collision::Aabb place(std::size_t i, const Collider& c) {
    fw::collision::Aabb b;
    placed_[i] = fw::collision::PlacedCollider::place(c, glm::dmat4(c.world), b);
    return b;
  }
  /// Our exact filter on Bullet's pair; no Bullet narrow phase runs.
  static void nearCallback(btBroadphasePair& pair, btCollisionDispatcher&, const btDispatcherInfo&) {
    const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
    auto* self = static_cast<Bullet*>(a->getUserPointer());
    const auto ia = static_cast<std::uint32_t>(a->getUserIndex()), ib = static_cast<std::uint32_t>(b->getUserIndex());
    if (fw::collision::collides(self->placed_[ia], self->placed_[ib]))
      self->found_.emplace_back(std::min(ia, ib), std::max(ia, ib));
  }

  const StepScene* scene_;
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_{&configuration_};
  btDbvtBroadphase broadphase_;
  btCollisionWorld collisionWorld_{&dispatcher_, &broadphase_, &configuration_};
  std::vector<fw::collision::PlacedCollider> placed_;
  std::vector<std::unique_ptr<btBoxShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  Pairs found_;
};

/// The process's resident set now (VmRSS of /proc/self/status), in KiB; 0 if unreadable.
std::size_t residentKiB() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return 0;
  char line[256];
  std::size_t kib = 0;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::sscanf(line, "VmRSS: %zu kB", &kib) == 1) break;
  }
  std::fclose(f);
  return kib;
}

/// Median, 10th and 90th percentile of the frame times in ms.
void report(const std::string& name, std::vector<double> ms, std::size_t pairs) {
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) { return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))]; };
  std::printf("%-8s median %.4f ms  p10 %.4f ms  p90 %.4f ms  (%zu frames, %zu pairs in the last)\n", name.c_str(),
              at(0.5), at(0.1), at(0.9), ms.size(), pairs);
}

template <class Peer>
void timeFrames(const std::string& name, Peer& peer, std::size_t first, std::size_t frames) {
  std::vector<double> ms;
  std::size_t pairs = 0;
  for (std::size_t f = first; f < first + frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    pairs = peer.frame(f).size();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  report(name, std::move(ms), pairs);
}

void run(std::size_t statics, std::size_t movers, std::size_t frames, std::size_t warmup, std::uint64_t seed) {
  bench::progress("building " + std::to_string(statics) + " statics and " + std::to_string(movers) + " movers");
  const StepScene s = makeStepScene(statics, movers, seed);
  Ours ours(s);
  Bullet bullet(s);
  std::size_t total = 0;
  for (std::size_t f = 0; f < warmup; ++f) {  // the check pass: the same pairs, frame by frame
    const Pairs a = ours.frame(f), b = bullet.frame(f);
    total += a.size();
    if (a != b) {
      Pairs diff;
      std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
      std::string which;
      for (const auto& [x, y] : diff) which += " (" + std::to_string(x) + ", " + std::to_string(y) + ")";
      bench::fail("frame " + std::to_string(f) + ": ours " + std::to_string(a.size()) + " pairs, Bullet " +
                  std::to_string(b.size()) + "; differing:" + which);
    }
  }
  bench::progress("checked " + std::to_string(warmup) + " frames, " + std::to_string(total) + " pairs in all");
  timeFrames("ours", ours, warmup, frames);
  timeFrames("bullet", bullet, warmup, frames);
}

}  // namespace

int main(int argc, char** argv) {
  const int status = bench::guarded("bench_world", [&] {
    bench::Flags flags(argc, argv,
                       "bench_world [flags]: World::step() against btCollisionWorld::performDiscreteCollisionDetection",
                       {{"statics", "static colliders (default 10000)"},
                        {"movers", "movers (default 100)"},
                        {"frames", "timed frames per peer (default 2000)"},
                        {"warmup", "untimed, checked frames first (default 50)"},
                        {"seed", "scene seed (default 21)"},
                        {"rss-only", "build a world of N colliders (N/100 movers), step --frames times, exit"}});
    const std::uint64_t seed = flags.number("seed", 21);
    if (const std::uint64_t n = flags.number("rss-only", 0); n != 0) {
      const StepScene s = makeStepScene(n - n / 100, n / 100, seed);
      const fw::scene::Scene scene = asScene(s);
      const std::size_t before = residentKiB();
      fw::world::World world(scene);
      std::size_t pairs = 0;
      for (std::size_t f = 0; f < flags.number("frames", 10); ++f) {
        for (std::size_t k = 0; k < s.base.size(); ++k) {
          world.setWorld(static_cast<InstanceId>(s.statics + k), s.moverWorld(k, f));
        }
        pairs += world.step().begin.size();
      }
      const std::size_t grown = residentKiB() - before;
      std::printf(
          "%llu colliders stepped (%zu contacts begun); the world grew the resident set by %zu KiB = %.0f bytes per "
          "collider\n",
          static_cast<unsigned long long>(n), pairs, grown,
          1024.0 * static_cast<double>(grown) / static_cast<double>(n));
      return;
    }
    run(flags.number("statics", 10000), flags.number("movers", 100), flags.number("frames", 2000),
        flags.number("warmup", 50), seed);
  });
  if (status != 0) return status;
  return bench::failureCount() == 0 ? 0 : 1;
}
