// collideBatch: many placed pairs at once, through the batch loop of batch_run.hpp (the float
// filters, then the exact stage, then the scalar test).
#include "fw/collision/batch.hpp"

#include "batch_run.hpp"

#include "fw/base/error.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <variant>

namespace fw::collision {

using detail::BoxLaneBlock;
using detail::compactBox;
using detail::ExactLaneBlock;
using detail::fillLane;
using detail::fillSphereExactLane;
using detail::fillSphereLane;
using detail::kAabbBox;
using detail::kExactFields;
using detail::kNotBox;
using detail::kObbBox;
using detail::kSphereLike;
using detail::PairPath;
using detail::pathOf;
using detail::SphereExactBlock;
using detail::SphereLaneBlock;
using detail::toFilterFloat;

namespace {

/// The kind compactBox gives `collider`.
std::uint32_t boxKind(const PlacedCollider& collider) {
  switch (collider.type()) {
    case ShapeType::Obb: return kObbBox;
    case ShapeType::Aabb: return kAabbBox;
    case ShapeType::Sphere:
    case ShapeType::Point: return kSphereLike;
    default: return kNotBox;
  }
}

/// The box of a box collider (an aabb as asBox): the exact shape the filter's lanes stand for.
inline WorldObb exactBox(const PlacedCollider& collider) {
  return collider.type() == ShapeType::Obb ? std::get_if<PlacedObb>(&collider.form())->box
                                           : asBox(*std::get_if<WorldAabb>(&collider.form()));
}

/// An exact box as the exact stage reads it: its double centre and half edges (e0, e1, e2; x, y,
/// z each), laid out as in WorldObb, and its kind.
struct ExactView {
  const double* centre;     ///< 3 doubles
  const double* halfEdges;  ///< 9 doubles
  std::uint32_t kind;       ///< kAabbBox or kObbBox
};

static_assert(sizeof(WorldObb) == 12 * sizeof(double), "a WorldObb is its centre and half edges, 12 plain doubles");

ExactView viewOf(const WorldObb& box, std::uint32_t kind) { return {&box.centre.x, &box.halfEdges[0].x, kind}; }

/// placed.cpp's canonical order of two obbs (bytesBefore on their WorldObb bytes, centre then half
/// edges): whether y comes first.
bool obbBefore(const ExactView& y, const ExactView& x) {
  std::uint64_t ky = 0, kx = 0;
  std::memcpy(&ky, y.centre, sizeof ky);
  std::memcpy(&kx, x.centre, sizeof kx);
  if (ky != kx) return ky < kx;
  const int c = std::memcmp(y.centre, x.centre, 3 * sizeof(double));
  if (c != 0) return c < 0;
  return std::memcmp(y.halfEdges, x.halfEdges, 9 * sizeof(double)) < 0;
}

/// Whether collides() tests the box pair (x, y as the pair gives them) as (y, x): an aabb before an
/// obb (WorldAabb's form index is the lower), two obbs by their bytes.
bool swapped(const ExactView& x, const ExactView& y) { return x.kind != y.kind ? x.kind > y.kind : obbBefore(y, x); }

/// Writes the box pair (x, y as the pair gives them) into lane `index` of the exact stage's block in
/// the order collides() tests it (swapped()); t = second centre - first centre, as fastSat forms it.
void fillExactLane(ExactLaneBlock& block, std::size_t index, const ExactView& x, const ExactView& y) {
  const bool swap = swapped(x, y);
  const ExactView& first = swap ? y : x;
  const ExactView& second = swap ? x : y;
  // Gathered first (uninitialised: every entry is written), so that the block's stores need no
  // checks for aliasing the shapes.
  std::array<double, kExactFields> lane;  // NOLINT(cppcoreguidelines-pro-type-member-init)
  for (int k = 0; k < 3; ++k) lane[k] = second.centre[k] - first.centre[k];
  std::memcpy(&lane[3], first.halfEdges, 9 * sizeof(double));
  std::memcpy(&lane[12], second.halfEdges, 9 * sizeof(double));
  for (std::size_t k = 0; k < kExactFields; ++k) block.field[k][index] = lane[k];
}

void checkSizes(std::size_t pairs, std::size_t out) {
  if (pairs != out) {
    throw fw::Error("collideBatch: " + std::to_string(pairs) + " pairs but " + std::to_string(out) +
                    " verdict slots (the spans must have the same size)");
  }
}

/// The centre and exact radius of a sphere-like collider (a point: radius 0).
WorldSphere sphereOf(const PlacedCollider& collider) {
  if (const auto* point = std::get_if<WorldPoint>(&collider.form())) return {point->position, 0.0};
  return *std::get_if<WorldSphere>(&collider.form());
}

/// The scalar sphere-box verdict from a batch's double forms: the test collides() runs (a point is
/// the sphere of radius 0 there too), on the same box made ready by the same prepare().
bool sphereBoxVerdict(const BoxBatch::Box& x, const std::array<double, 9>& exactX, const BoxBatch::Box& y,
                      const std::array<double, 9>& exactY) {
  const bool sphereFirst = x.kind == kSphereLike;
  const BoxBatch::Box& s = sphereFirst ? x : y;
  const BoxBatch::Box& b = sphereFirst ? y : x;
  const std::array<double, 9>& edges = sphereFirst ? exactY : exactX;
  const WorldSphere sphere{{s.centre[0], s.centre[1], s.centre[2]}, (sphereFirst ? exactX : exactY)[0]};
  const WorldObb box{{b.centre[0], b.centre[1], b.centre[2]},
                     {glm::dvec3(edges[0], edges[1], edges[2]), glm::dvec3(edges[3], edges[4], edges[5]),
                      glm::dvec3(edges[6], edges[7], edges[8])}};
  return intersects(sphere, prepare(box));
}

}  // namespace

BoxBatch::Box detail::compactBox(const PlacedCollider& collider) {
  BoxBatch::Box box;
  box.kind = boxKind(collider);
  if (box.kind == kNotBox) return box;
  if (box.kind == kSphereLike) {
    const WorldSphere sphere = sphereOf(collider);
    for (int k = 0; k < 3; ++k) box.centre[k] = sphere.centre[k];
    box.halfEdges[0] = toFilterFloat(sphere.radius);
    return box;
  }
  const WorldObb shape = box.kind == kObbBox ? std::get_if<PlacedObb>(&collider.form())->box  // the kind is the index
                                             : asBox(*std::get_if<WorldAabb>(&collider.form()));
  for (int k = 0; k < 3; ++k) box.centre[k] = shape.centre[k];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) box.halfEdges[3 * i + k] = toFilterFloat(shape.halfEdges[i][k]);
  }
  return box;
}

void BoxBatch::assign(std::span<const PlacedCollider> colliders, std::span<const std::uint32_t> order) {
  constexpr std::size_t kGatherAhead = 16;  // colliders ahead, enough to cover a cache miss
  colliders_ = colliders;
  order_ = order;
  const std::size_t count = order.empty() ? colliders.size() : order.size();
  boxes_.resize(count);
  exact_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    if (!order.empty() && k + kGatherAhead < count) {  // a gather: each collider fetched ahead
      const auto* ahead = reinterpret_cast<const char*>(&colliders[order[k + kGatherAhead]]);
      for (std::size_t b = 0; b < sizeof(PlacedCollider); b += 64) __builtin_prefetch(ahead + b);
      __builtin_prefetch(ahead + sizeof(PlacedCollider) - 1);
    }
    const PlacedCollider& collider = order.empty() ? colliders[k] : colliders[order[k]];
    boxes_[k] = detail::compactBox(collider);
    if (boxes_[k].kind == kNotBox) continue;
    if (boxes_[k].kind == kSphereLike) {
      exact_[k] = {sphereOf(collider).radius};
      continue;
    }
    const WorldObb shape = exactBox(collider);
    std::memcpy(exact_[k].data(), &shape.halfEdges[0].x, sizeof(exact_[k]));
  }
}

namespace {

/// runBatch's source over placed pairs (batch_run.hpp): each box pair compacted as its lane is
/// filled. Sphere pairs take the scalar test here: it reads the same placed forms, which is cheaper
/// than compacting them per pair (the BoxBatch entry compacts them once per frame).
class PlacedSource {
 public:
  explicit PlacedSource(std::span<const PlacedPair> pairs) : pairs_(pairs) {}
  PairPath path(std::size_t i) {
    if (pathOf(boxKind(*pairs_[i].a), boxKind(*pairs_[i].b)) != PairPath::Box) return PairPath::Scalar;
    a_ = compactBox(*pairs_[i].a);  // pair i's compact boxes, for fillBox
    b_ = compactBox(*pairs_[i].b);
    return PairPath::Box;
  }
  void fillBox(std::size_t, BoxLaneBlock& block, std::size_t lane) const { fillLane(block, lane, a_, b_); }
  void fillExact(std::size_t i, ExactLaneBlock& block, std::size_t lane) const {
    const PlacedCollider& x = *pairs_[i].a;
    const PlacedCollider& y = *pairs_[i].b;
    const WorldObb bx = exactBox(x), by = exactBox(y);
    fillExactLane(block, lane, viewOf(bx, boxKind(x)), viewOf(by, boxKind(y)));
  }
  // path() never gives PairPath::Sphere.
  static void fillSphere(std::size_t, SphereLaneBlock&, std::size_t) {}
  static void fillSphereExact(std::size_t, SphereExactBlock&, std::size_t) {}
  [[nodiscard]] bool sphereScalar(std::size_t i) const { return scalar(i); }
  [[nodiscard]] bool scalar(std::size_t i) const { return collides(*pairs_[i].a, *pairs_[i].b); }

 private:
  std::span<const PlacedPair> pairs_;
  BoxBatch::Box a_, b_;
};

/// runBatch's source over index pairs into a BoxBatch: its compact boxes and exact half edges.
class IndexSource {
 public:
  IndexSource(const BoxBatch& batch, std::span<const IndexPair> pairs)
      : batch_(batch), boxes_(batch.boxes()), exact_(batch.exactShapes()), pairs_(pairs) {}
  PairPath path(std::size_t i) const { return pathOf(boxes_[pairs_[i].a].kind, boxes_[pairs_[i].b].kind); }
  void fillBox(std::size_t i, BoxLaneBlock& block, std::size_t lane) const {
    fillLane(block, lane, boxes_[pairs_[i].a], boxes_[pairs_[i].b]);
  }
  void fillExact(std::size_t i, ExactLaneBlock& block, std::size_t lane) const {
    const BoxBatch::Box& x = boxes_[pairs_[i].a];
    const BoxBatch::Box& y = boxes_[pairs_[i].b];
    fillExactLane(block, lane, {x.centre, exact_[pairs_[i].a].data(), x.kind},
                  {y.centre, exact_[pairs_[i].b].data(), y.kind});
  }
  void fillSphere(std::size_t i, SphereLaneBlock& block, std::size_t lane) const {
    fillSphereLane(block, lane, boxes_[pairs_[i].a], boxes_[pairs_[i].b]);
  }
  void fillSphereExact(std::size_t i, SphereExactBlock& block, std::size_t lane) const {
    const bool sphereFirst = boxes_[pairs_[i].a].kind == kSphereLike;
    const std::uint32_t s = sphereFirst ? pairs_[i].a : pairs_[i].b, b = sphereFirst ? pairs_[i].b : pairs_[i].a;
    fillSphereExactLane(block, lane, boxes_[b].centre, exact_[b].data(), boxes_[s].centre, exact_[s][0]);
  }
  [[nodiscard]] bool sphereScalar(std::size_t i) const {
    const std::uint32_t a = pairs_[i].a, b = pairs_[i].b;
    return sphereBoxVerdict(boxes_[a], exact_[a], boxes_[b], exact_[b]);
  }
  [[nodiscard]] bool scalar(std::size_t i) const {
    return collides(batch_.collider(pairs_[i].a), batch_.collider(pairs_[i].b));
  }

 private:
  const BoxBatch& batch_;
  std::span<const BoxBatch::Box> boxes_;
  std::span<const std::array<double, 9>> exact_;
  std::span<const IndexPair> pairs_;
};

/// The first pair of `pairs` that names an index past `size`, or pairs.size() (a branch-free
/// maximum over all pairs first: the usual case, every index in range, costs a vector pass).
std::size_t firstOutOfRange(std::span<const IndexPair> pairs, std::size_t size) {
  std::uint32_t largest = 0;
  for (const IndexPair& p : pairs) largest = std::max(largest, std::max(p.a, p.b));
  if (pairs.empty() || largest < size) return pairs.size();
  std::size_t i = 0;
  while (pairs[i].a < size && pairs[i].b < size) ++i;
  return i;
}

}  // namespace

void collideBatch(std::span<const PlacedPair> pairs, std::span<bool> out, BatchStats* stats) {
  checkSizes(pairs.size(), out.size());
  PlacedSource source(pairs);
  detail::runBatch(pairs.size(), source, out, stats);
}

void collideBatch(std::span<const PlacedPair> pairs, std::span<bool> out) { collideBatch(pairs, out, nullptr); }

void collideBatch(const BoxBatch& batch, std::span<const IndexPair> pairs, std::span<bool> out, BatchStats* stats) {
  checkSizes(pairs.size(), out.size());
  const std::size_t size = batch.size();
  if (const std::size_t i = firstOutOfRange(pairs, size); i != pairs.size()) {
    throw fw::Error("collideBatch: pair " + std::to_string(i) + " names collider " +
                    std::to_string(std::max(pairs[i].a, pairs[i].b)) + " of a batch of " + std::to_string(size) +
                    " (expected indices below the batch size)");
  }
  IndexSource source(batch, pairs);
  detail::runBatch(pairs.size(), source, out, stats);
}

}  // namespace fw::collision
