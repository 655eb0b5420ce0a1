// The step's scene and peers (step_peers.hpp).
#include "step_peers.hpp"

#include "bench_common.hpp"

#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

namespace bench {

using fw::collision::Collider;

glm::mat4 StepScene::moverWorld(std::size_t k, std::size_t f) const {
  const float t = 0.05f * static_cast<float>(f);
  const glm::vec3 d = 0.5f * glm::vec3(std::sin(t + phase[k].x), std::sin(t + phase[k].y), std::sin(t + phase[k].z));
  return glm::translate(glm::mat4(1.0f), d) * base[k];
}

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

OursStep::OursStep(const StepScene& s) : scene_(&s), world_(asScene(s)) {}

StepPairs OursStep::frame(std::size_t f) {
  for (std::size_t k = 0; k < scene_->base.size(); ++k) {
    world_.setWorld(static_cast<fw::world::InstanceId>(scene_->statics + k), scene_->moverWorld(k, f));
  }
  const fw::world::StepResult r = world_.step();  // the events are part of the frame
  (void)r.begin.size();
  StepPairs out;
  for (const auto& c : world_.contacts()) out.emplace_back(c.a, c.b);
  return out;
}

namespace {

btVector3 bt(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

/// Bullet's objects (each a box of the world bounds) and the placed colliders the filter reads.
struct BulletStep::State {
  const StepScene* scene;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld collisionWorld{&dispatcher, &broadphase, &configuration};
  std::vector<fw::collision::PlacedCollider> placed;
  std::vector<std::unique_ptr<btBoxShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  StepPairs found;

  fw::collision::Aabb place(std::size_t i, const Collider& c) {
    fw::collision::Aabb b;
    placed[i] = fw::collision::PlacedCollider::place(c, glm::dmat4(c.world), b);
    return b;
  }
  void add(std::size_t i);
  /// Our exact filter on Bullet's pair; no Bullet narrow phase runs.
  static void nearCallback(btBroadphasePair& pair, btCollisionDispatcher&, const btDispatcherInfo&) {
    const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
    auto* self = static_cast<State*>(a->getUserPointer());
    const auto ia = static_cast<std::uint32_t>(a->getUserIndex()), ib = static_cast<std::uint32_t>(b->getUserIndex());
    if (fw::collision::collides(self->placed[ia], self->placed[ib]))
      self->found.emplace_back(std::min(ia, ib), std::max(ia, ib));
  }
};

void BulletStep::State::add(std::size_t i) {
  const fw::collision::Aabb b = place(i, scene->objects[i]);
  const glm::vec3 pad = 1e-3f * (b.max - b.min) + 1e-4f;  // Bullet's box holds ours after its own rounding
  // Note: btBoxShape's constructor shrinks small boxes (its "safe margin"); with a zero margin
  // and the half extents set afterwards, its AABB is exactly the box.
  shapes[i] = std::make_unique<btBoxShape>(bt(0.5f * (b.max - b.min) + pad));
  shapes[i]->setMargin(0.0f);
  shapes[i]->setImplicitShapeDimensions(bt(0.5f * (b.max - b.min) + pad));
  objects[i] = std::make_unique<btCollisionObject>();
  objects[i]->setCollisionShape(shapes[i].get());
  objects[i]->setUserIndex(static_cast<int>(i));
  objects[i]->setUserPointer(this);
  objects[i]->getWorldTransform().setOrigin(bt(0.5f * (b.min + b.max)));
  if (i < scene->statics) {
    objects[i]->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    objects[i]->setActivationState(ISLAND_SLEEPING);  // updateAabbs skips it (statics do not move)
    collisionWorld.addCollisionObject(objects[i].get(), btBroadphaseProxy::StaticFilter,
                                      btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  } else {
    collisionWorld.addCollisionObject(objects[i].get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  }
}

BulletStep::BulletStep(const StepScene& s) : state_(std::make_unique<State>()) {
  State& st = *state_;
  st.scene = &s;
  st.collisionWorld.setForceUpdateAllAabbs(false);
  st.dispatcher.setNearCallback(&State::nearCallback);
  st.placed.resize(s.objects.size());
  st.objects.resize(s.objects.size());
  st.shapes.resize(s.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) st.add(i);
}

BulletStep::~BulletStep() {
  for (const auto& o : state_->objects) state_->collisionWorld.removeCollisionObject(o.get());
}

StepPairs BulletStep::frame(std::size_t f) {
  State& st = *state_;
  for (std::size_t k = 0; k < st.scene->base.size(); ++k) {
    const std::size_t i = st.scene->statics + k;
    Collider c = st.scene->objects[i];
    c.world = st.scene->moverWorld(k, f);
    const fw::collision::Aabb b = st.place(i, c);
    st.objects[i]->getWorldTransform().setOrigin(bt(0.5f * (b.min + b.max)));
  }
  st.found.clear();
  st.collisionWorld.performDiscreteCollisionDetection();
  std::sort(st.found.begin(), st.found.end());
  return st.found;
}

std::vector<std::size_t> checkStepPeers(const StepScene& s, std::size_t frames) {
  OursStep ours(s);
  BulletStep bullet(s);
  std::vector<std::size_t> counts;
  for (std::size_t f = 0; f < frames; ++f) {
    const StepPairs a = ours.frame(f), b = bullet.frame(f);
    counts.push_back(a.size());
    if (a == b) continue;
    StepPairs diff;
    std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
    std::string which;
    for (const auto& [x, y] : diff) which += " (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    fail("step frame " + std::to_string(f) + ": ours " + std::to_string(a.size()) + " pairs, Bullet " +
         std::to_string(b.size()) + "; differing:" + which);
  }
  return counts;
}

}  // namespace bench
