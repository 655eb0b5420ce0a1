// A collider validated and placed once: its exact world form in double precision.
//
// Make one per collider per frame (PlacedCollider::place validates: it is the checked entry for
// untrusted input, as collidesWith is); then test it against any number of others with the placed
// door collides() or the batched door collideBatch(), which check nothing and place nothing. The
// verdicts are those of collidesWith(a, b, Algorithm::Robust) bit for bit: both place the same way
// and run the same tests in the same canonical order.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/pair_tests.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <variant>
#include <vector>

namespace fw::collision {

/// A collider made ready for pair tests.
class PlacedCollider {
 public:
  /// The world form of a non-bvh collider; the alternative index is the ShapeType's value, skipping
  /// bvh (formType() maps it).
  using Form = std::variant<WorldPoint, WorldSphere, WorldAabb, PlacedObb, WorldCapsule, PlacedHull, WorldCylinder>;

  PlacedCollider() = default;
  /// Validates `collider` (fw::Error as validate()) and places it by its own world matrix.
  [[nodiscard]] static PlacedCollider place(const Collider& collider);
  /// Validates `collider` and places it by `world` instead of collider.world (which must be valid
  /// too); `world` must be finite and affine, else fw::Error.
  [[nodiscard]] static PlacedCollider place(const Collider& collider, const glm::dmat4& world);
  /// place(collider, world) that also writes worldBounds(collider, world) to `bounds`, in the same
  /// one walk of the collider tree (validation, placement and bounds together). fw::Error as
  /// place(), or as worldBounds() when the bounds leave the float range.
  /// @param collider  the collider (validated)
  /// @param world     the placing matrix, replacing collider.world (finite and affine)
  /// @param bounds    receives the float world bounds, rounded outward (Aabb::empty() for an empty bvh)
  [[nodiscard]] static PlacedCollider place(const Collider& collider, const glm::dmat4& world, Aabb& bounds);
  /// The world form of one non-bvh collider placed by `world`, unchecked (collidesWith's leaves).
  [[nodiscard]] static Form placeForm(const Collider& leaf, const glm::dmat4& world);

  /// The collider's shape type.
  [[nodiscard]] ShapeType type() const { return leaves_ ? ShapeType::Bvh : formType(form_.index()); }
  /// The shape type of a Form alternative index (every type but bvh, in order).
  [[nodiscard]] static constexpr ShapeType formType(std::size_t index) {
    return static_cast<ShapeType>(index < static_cast<std::size_t>(ShapeType::Bvh) ? index : index + 1);
  }
  /// The world form (a bvh's is the default point: use leaves()).
  [[nodiscard]] const Form& form() const { return form_; }
  /// A bvh's non-bvh leaves, placed by their composed matrices, depth first (empty otherwise).
  [[nodiscard]] std::span<const PlacedCollider> leaves() const {
    return leaves_ ? std::span<const PlacedCollider>(*leaves_) : std::span<const PlacedCollider>();
  }

 private:
  /// The one walk of place(): every node checked (detail::checkNode), every leaf placed by its
  /// composed matrix and, with `bounds`, its bounds united into *bounds.
  [[nodiscard]] static PlacedCollider placeWalk(const Collider& collider, const glm::dmat4& world, Aabb* bounds);

  Form form_;
  // A bvh's placed leaves (shared and immutable, so copies are cheap); null for every other type.
  // Kept out of line: a placed box is ~100 bytes, and pair tests stream them.
  std::shared_ptr<const std::vector<PlacedCollider>> leaves_;
};

/// Two placed colliders to test (both must outlive the call).
struct PlacedPair {
  const PlacedCollider* a = nullptr;  ///< first collider
  const PlacedCollider* b = nullptr;  ///< second collider
};

/// The placed door: true iff the two placed colliders share a point (robust semantics; symmetric;
/// a bvh collides iff one of its leaves does). No validation, no placement, no allocation.
/// @param a, b  colliders made by PlacedCollider::place
[[nodiscard]] bool collides(const PlacedCollider& a, const PlacedCollider& b);

/// The verdict of two world forms, put in a canonical order first (type, then bytes), so that
/// (a, b) and (b, a) run the very same computation.
[[nodiscard]] bool collides(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

/// The batched door: out[i] = collides(*pairs[i].a, *pairs[i].b) for every i, with the same
/// verdicts, many pairs at once (box pairs through a vectorised filter whose undecided lanes take
/// the scalar test; batch.hpp has the form over a BoxBatch and index pairs). fw::Error if the spans
/// differ in size. (std::vector<bool> has no span: use a bool array.)
/// @param pairs  the pairs to test (their colliders outlive the call)
/// @param out    one verdict slot per pair
void collideBatch(std::span<const PlacedPair> pairs, std::span<bool> out);

}  // namespace fw::collision
