// fw::world::moveAndSlide: the obstacles within reach of the move, the bisection of a blocked step,
// the contact normal of the blocker and the slide of what remains (docs/motion.md).
#include "fw/world/motion.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <variant>

namespace fw::world {

namespace {

/// Bisection halvings at most: 2^-60 of a step is below any float position's resolution.
constexpr int kMaxHalvings = 60;
/// A remaining translation shorter than this part of the tolerance is done.
constexpr double kNegligible = 1e-3;

/// A collider that can block the move, placed once.
struct Obstacle {
  InstanceId id = 0;
  collision::PlacedCollider placed;
  collision::Aabb bounds;
};

/// The mover at trial offsets from its start: each trial places the instance in the world by the
/// very matrix the move may leave it at, so that what was tested is what World holds.
class Trial {
 public:
  Trial(World& world, InstanceId id, const glm::mat4& start) : world_(world), id_(id), start_(start) {}

  /// The instance world matrix at `offset` from the start (the translation column moved, in float).
  [[nodiscard]] glm::mat4 matrixAt(const glm::dvec3& offset) const {
    glm::mat4 m = start_;
    m[3] += glm::vec4(glm::vec3(offset), 0.0f);
    return m;
  }
  /// The mover placed at `offset` (World::setWorld, then its world collider placed), its bounds
  /// written to `bounds`.
  [[nodiscard]] collision::PlacedCollider at(const glm::dvec3& offset, collision::Aabb& bounds) {
    world_.setWorld(id_, matrixAt(offset));
    const collision::Collider& c = world_.collider(id_);
    return collision::PlacedCollider::place(c, glm::dmat4(c.world), bounds);
  }

 private:
  World& world_;
  InstanceId id_;
  glm::mat4 start_;
};

/// The first obstacle (in id order) the placed mover collides with.
std::optional<std::size_t> firstBlocker(const collision::PlacedCollider& mover, const collision::Aabb& bounds,
                                        std::span<const Obstacle> obstacles) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (obstacles[i].bounds.overlaps(bounds) && collision::collides(mover, obstacles[i].placed)) return i;
  }
  return std::nullopt;
}

/// Every collider but the mover and the triggers whose bounds meet `reach`, in id order, placed;
/// those the mover overlaps at the start go to `startInside` instead.
std::vector<Obstacle> gatherObstacles(const World& world, InstanceId mover, const collision::Aabb& reach,
                                      const collision::PlacedCollider& start, std::vector<InstanceId>& startInside) {
  std::vector<Obstacle> out;
  std::vector<InstanceId> near;
  world.overlapping(reach, near);
  for (InstanceId id : near) {
    if (id == mover || world.role(id) == Role::Trigger) continue;
    const collision::Aabb b = world.bounds(id);
    collision::PlacedCollider placed = world.placed(id);
    if (collision::collides(start, placed)) {
      startInside.push_back(id);
    } else {
      out.push_back({id, std::move(placed), b});
    }
  }
  return out;
}

/// The free and blocked ends of a bisected step, as parts s of it (lo free, hi blocked).
struct Bisection {
  double lo = 0.0, hi = 1.0;
  std::size_t blocker = 0;  // the obstacle blocking at hi
};

/// Halves [lo, hi] of the step from `from` along `step` (free at lo = 0, blocked at hi = 1 by
/// obstacle `blocker`) until hi - lo covers at most `tolerance` of length.
Bisection bisect(Trial& trial, std::span<const Obstacle> obstacles, const glm::dvec3& from, const glm::dvec3& step,
                 std::size_t blocker, double tolerance) {
  Bisection b;
  b.blocker = blocker;
  const double length = glm::length(step);
  for (int k = 0; k < kMaxHalvings && (b.hi - b.lo) * length > tolerance; ++k) {
    const double mid = 0.5 * (b.lo + b.hi);
    collision::Aabb bounds;
    const collision::PlacedCollider p = trial.at(from + mid * step, bounds);
    if (const auto hit = firstBlocker(p, bounds, obstacles)) {
      b.hi = mid;
      b.blocker = *hit;
    } else {
      b.lo = mid;
    }
  }
  return b;
}

/// The point of triangle abc nearest the origin (Ericson's closest point on a triangle, with the
/// query point at the origin: the Voronoi regions of the vertices, then the edges, then the face).
glm::dvec3 nearestOnTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const glm::dvec3 bp = -b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const glm::dvec3 cp = -c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // a degenerate (flat) triangle: its edges are other triangles' too
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

/// The point of conv(A - B) nearest the origin, over every triangle of the difference's points (at
/// most 64: brute force, exact up to rounding; the cores are apart at a free position, so the
/// origin is outside and the nearest point lies on a triangle of hull vertices).
glm::dvec3 nearestDifference(const collision::ConvexHull& a, const collision::ConvexHull& b) {
  std::vector<glm::dvec3> d;
  for (int i = 0; i < a.count; ++i) {
    for (int j = 0; j < b.count; ++j) d.push_back(a.points[i] - b.points[j]);
  }
  std::sort(d.begin(), d.end(), [](const glm::dvec3& x, const glm::dvec3& y) {
    return x.x != y.x ? x.x < y.x : x.y != y.y ? x.y < y.y : x.z < y.z;
  });
  d.erase(std::unique(d.begin(), d.end()), d.end());
  glm::dvec3 best = d[0];
  const auto keep = [&](const glm::dvec3& p) {
    if (glm::dot(p, p) < glm::dot(best, best)) best = p;
  };
  for (std::size_t i = 0; i < d.size(); ++i) {
    keep(d[i]);
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      keep(nearestOnTriangle(d[i], d[j], d[j]));
      for (std::size_t k = j + 1; k < d.size(); ++k) keep(nearestOnTriangle(d[i], d[j], d[k]));
    }
  }
  return best;
}

/// The non-bvh leaves of a placed collider (a non-bvh one is its own leaf).
std::span<const collision::PlacedCollider> leavesOf(const collision::PlacedCollider& p) {
  return p.type() == collision::ShapeType::Bvh ? p.leaves() : std::span<const collision::PlacedCollider>(&p, 1);
}

/// The convex core and ball of a leaf.
collision::ConvexHull hullOf(const collision::PlacedCollider& leaf) {
  return std::visit([](const auto& form) { return collision::toHull(form); }, leaf.form());
}

/// The unit contact normal of the blocker on the mover (pointing toward the mover): the first leaf
/// pair that collides at the blocked position, judged at the free one by the nearest points of their
/// cores. Falls back to minus the step's direction when the cores touch (a normal is then undefined)
/// or the estimate does not oppose the step (a verdict inside the band).
glm::dvec3 contactNormal(const collision::PlacedCollider& freeMover, const collision::PlacedCollider& blockedMover,
                         const collision::PlacedCollider& blocker, const glm::dvec3& step) {
  const glm::dvec3 fallback = -glm::normalize(step);
  const auto freeLeaves = leavesOf(freeMover), blockedLeaves = leavesOf(blockedMover);
  for (std::size_t i = 0; i < blockedLeaves.size(); ++i) {
    for (const collision::PlacedCollider& other : leavesOf(blocker)) {
      if (!collision::collides(blockedLeaves[i].form(), other.form())) continue;
      const glm::dvec3 v = nearestDifference(hullOf(freeLeaves[i]), hullOf(other));
      const double length = glm::length(v);
      if (!(length > 0.0) || !std::isfinite(length)) return fallback;
      const glm::dvec3 n = v / length;
      return glm::dot(n, step) < 0.0 ? n : fallback;
    }
  }
  return fallback;
}

/// What remains of a blocked translation, slid: its component into `n` removed; where that runs
/// into an earlier normal of this move, along the crease of the two; where that too runs into one,
/// nothing (a corner).
glm::dvec3 slide(const glm::dvec3& remaining, std::vector<glm::dvec3>& normals, const glm::dvec3& n) {
  const auto into = [](const glm::dvec3& r, const glm::dvec3& m) { return glm::dot(r, m) < -1e-12 * glm::length(r); };
  const auto projected = [](const glm::dvec3& r, const glm::dvec3& m) {
    return glm::dot(r, m) < 0.0 ? r - glm::dot(r, m) * m : r;
  };
  glm::dvec3 r = projected(remaining, n);
  for (const glm::dvec3& m : normals) {
    if (!into(r, m)) continue;
    glm::dvec3 crease = glm::cross(m, n);
    const double c = glm::length(crease);
    if (!(c > 1e-9)) return glm::dvec3(0.0);
    crease /= c;
    r = glm::dot(remaining, crease) * crease;
    break;
  }
  normals.push_back(n);
  for (const glm::dvec3& m : normals) {
    if (into(r, m)) return glm::dvec3(0.0);
  }
  return r;
}

/// Throws fw::Error unless the move's arguments are usable.
void checkArguments(const World& world, InstanceId mover, const glm::vec3& translation, const MoveOptions& options) {
  if (!world.hasCollider(mover)) {
    throw Error("moveAndSlide: instance \"" + world.name(mover) + "\" has no collider in the world");
  }
  if (!std::isfinite(translation.x) || !std::isfinite(translation.y) || !std::isfinite(translation.z))
    throw Error("moveAndSlide: the translation must be finite");
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance)) {
    throw Error("moveAndSlide: MoveOptions::tolerance must be finite and > 0, got " +
                std::to_string(options.tolerance));
  }
  if (options.maxSlides < 0) {
    throw Error("moveAndSlide: MoveOptions::maxSlides must be >= 0, got " + std::to_string(options.maxSlides));
  }
}

/// The move itself (moveAndSlide's steps 1 to 4 of docs/motion.md); trials leave the mover placed
/// anywhere on the way when they throw.
MoveResult move(World& world, InstanceId mover, const glm::mat4& moverWorld, const glm::vec3& translation,
                const MoveOptions& options) {
  MoveResult result;
  Trial trial(world, mover, moverWorld);
  collision::Aabb bounds;
  const collision::PlacedCollider start = trial.at(glm::dvec3(0.0), bounds);
  // Every position of the move lies within |translation| of the start (each slide only shortens
  // what remains), so the mover's start bounds grown by that much hold every obstacle it can meet.
  const float reach = glm::length(translation) + static_cast<float>(options.tolerance);
  const collision::Aabb within{bounds.min - reach, bounds.max + reach};
  const std::vector<Obstacle> obstacles = gatherObstacles(world, mover, within, start, result.startInside);

  glm::dvec3 position(0.0), remaining(translation);
  std::vector<glm::dvec3> normals;
  for (int k = 0; k <= options.maxSlides; ++k) {
    if (glm::length(remaining) <= kNegligible * options.tolerance) break;
    collision::Aabb endBounds;
    const collision::PlacedCollider end = trial.at(position + remaining, endBounds);
    const std::optional<std::size_t> blocked = firstBlocker(end, endBounds, obstacles);
    if (!blocked) {
      position += remaining;
      break;
    }
    const Bisection b = bisect(trial, obstacles, position, remaining, *blocked, options.tolerance);
    collision::Aabb unused;
    const collision::PlacedCollider atBlocked = trial.at(position + b.hi * remaining, unused);
    const collision::PlacedCollider atFree = trial.at(position + b.lo * remaining, unused);
    const Obstacle& blocker = obstacles[b.blocker];
    const glm::dvec3 n = contactNormal(atFree, atBlocked, blocker.placed, remaining);
    position += b.lo * remaining;
    result.hits.push_back({blocker.id, n, position});
    // The last iteration keeps the bisected position and drops what remains.
    remaining = k < options.maxSlides ? slide((1.0 - b.lo) * remaining, normals, n) : glm::dvec3(0.0);
  }
  result.world = trial.matrixAt(position);
  result.moved = position;
  world.setWorld(mover, result.world);
  return result;
}

}  // namespace

MoveResult moveAndSlide(World& world, InstanceId mover, const glm::mat4& moverWorld, const glm::vec3& translation,
                        const MoveOptions& options) {
  checkArguments(world, mover, translation, options);
  try {
    return move(world, mover, moverWorld, translation, options);
  } catch (...) {
    // A refused trial (say, bounds beyond the float range far out): the mover goes back to its start.
    try {
      world.setWorld(mover, moverWorld);
    } catch (...) {  // moverWorld itself was refused: then the world never changed
    }
    throw;
  }
}

}  // namespace fw::world
