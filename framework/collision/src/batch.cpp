// collideBatch: many placed pairs at once, through the batch loop of batch_run.hpp.
#include "fw/collision/batch.hpp"

#include "batch_run.hpp"

#include "fw/base/error.hpp"

#include <algorithm>
#include <string>
#include <variant>

namespace fw::collision {

using detail::BoxLaneBlock;
using detail::compactBox;
using detail::fillLane;
using detail::filterTakes;
using detail::kAabbBox;
using detail::kNotBox;
using detail::kObbBox;
using detail::runBatch;
using detail::toFilterFloat;

namespace {

/// The kind compactBox gives `collider`.
std::uint32_t boxKind(const PlacedCollider& collider) {
  switch (collider.type()) {
    case ShapeType::Obb: return kObbBox;
    case ShapeType::Aabb: return kAabbBox;
    default: return kNotBox;
  }
}

void checkSizes(std::size_t pairs, std::size_t out) {
  if (pairs != out) {
    throw fw::Error("collideBatch: " + std::to_string(pairs) + " pairs but " + std::to_string(out) +
                    " verdict slots (the spans must have the same size)");
  }
}

}  // namespace

BoxBatch::Box detail::compactBox(const PlacedCollider& collider) {
  BoxBatch::Box box;
  box.kind = boxKind(collider);
  if (box.kind == kNotBox) return box;
  const WorldObb shape = box.kind == kObbBox ? std::get_if<PlacedObb>(&collider.form())->box  // the kind is the index
                                             : asBox(*std::get_if<WorldAabb>(&collider.form()));
  for (int k = 0; k < 3; ++k) box.centre[k] = shape.centre[k];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) box.halfEdges[3 * i + k] = toFilterFloat(shape.halfEdges[i][k]);
  }
  return box;
}

void BoxBatch::assign(std::span<const PlacedCollider> colliders, std::span<const std::uint32_t> order) {
  colliders_ = colliders;
  order_ = order;
  if (order.empty()) {
    boxes_.resize(colliders.size());
    std::transform(colliders.begin(), colliders.end(), boxes_.begin(), detail::compactBox);
    return;
  }
  boxes_.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) boxes_[k] = detail::compactBox(colliders[order[k]]);
}

void collideBatch(std::span<const PlacedPair> pairs, std::span<bool> out, BatchStats* stats) {
  checkSizes(pairs.size(), out.size());
  BoxBatch::Box a, b;  // pair i's compact boxes, made by takes(i) for fill(i, ...)
  runBatch(
      pairs.size(),
      [&](std::size_t i) {
        a = compactBox(*pairs[i].a);
        b = compactBox(*pairs[i].b);
        return filterTakes(a.kind, b.kind);
      },
      [&](std::size_t, BoxLaneBlock& block, std::size_t lane) { fillLane(block, lane, a, b); },
      [&](std::size_t i) { return collides(*pairs[i].a, *pairs[i].b); }, out, stats);
}

void collideBatch(std::span<const PlacedPair> pairs, std::span<bool> out) { collideBatch(pairs, out, nullptr); }

void collideBatch(const BoxBatch& batch, std::span<const IndexPair> pairs, std::span<bool> out, BatchStats* stats) {
  checkSizes(pairs.size(), out.size());
  const std::span<const BoxBatch::Box> boxes = batch.boxes();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].a >= boxes.size() || pairs[i].b >= boxes.size()) {
      throw fw::Error("collideBatch: pair " + std::to_string(i) + " names collider " +
                      std::to_string(std::max(pairs[i].a, pairs[i].b)) + " of a batch of " +
                      std::to_string(boxes.size()) + " (expected indices below the batch size)");
    }
  }
  runBatch(
      pairs.size(), [&](std::size_t i) { return filterTakes(boxes[pairs[i].a].kind, boxes[pairs[i].b].kind); },
      [&](std::size_t i, BoxLaneBlock& block, std::size_t lane) {
        fillLane(block, lane, boxes[pairs[i].a], boxes[pairs[i].b]);
      },
      [&](std::size_t i) { return collides(batch.collider(pairs[i].a), batch.collider(pairs[i].b)); }, out, stats);
}

}  // namespace fw::collision
