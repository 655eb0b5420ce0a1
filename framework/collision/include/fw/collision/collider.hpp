// The Collider value (type, local parameters, world matrix, BVH children) and the checked door
// `collidesWith`, which routes every ordered pair of shape types through one table to the pair
// tests of the chosen algorithm (src/dispatch.cpp).
//
// Semantics (docs/collision.md, "Collider semantics"): closed sets, touching collides; an obb is
// exactly Wm * box (a parallelepiped under shear); an aabb is the world bounds of Wm * box; radii
// scale by the largest column length of Wm; a bvh collides iff one of its leaves does (empty: never);
// NaN / Inf / non-affine matrices / negative radii / min > max are rejected with fw::Error.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/capsule.hpp"
#include "fw/collision/cylinder.hpp"
#include "fw/collision/hull.hpp"
#include "fw/collision/obb.hpp"
#include "fw/collision/point.hpp"
#include "fw/collision/sphere.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace fw::collision {

/// The shape of a collider. The order is the row/column order of the dispatch table (bvh excluded);
/// the values are the plug-in ABI's TESTBED_SHAPE_* numbers.
enum class ShapeType : std::uint8_t { Point, Sphere, Aabb, Obb, Capsule, Bvh, Hull, Cylinder };
inline constexpr int kShapeTypeCount = 8;

/// Which pair tests answer: ours (exact up to the band for every shape), or the course's
/// (docs/collision.md, "Legacy and robust").
enum class Algorithm : std::uint8_t { Robust, Legacy };

/// The lower-case name used in case files and scenes ("point", ..., "bvh").
[[nodiscard]] std::string_view shapeTypeName(ShapeType type);
/// Parses a name (case-insensitive, "oobb" accepted for obb); nullopt if unknown.
[[nodiscard]] std::optional<ShapeType> parseShapeType(std::string_view name);
/// How many params a type takes: point 3, sphere 4, aabb/obb 6, capsule 7, cylinder 7, bvh 0, hull 0 (its
/// points are Collider::hull).
[[nodiscard]] int paramCount(ShapeType type);

struct Collider;

/// The children of a bvh collider: a std::vector<Collider> whose copy, copy/move assignment and
/// destruction walk the tree with an explicit stack, so a tree nested 100,000 levels deep is copied
/// and freed without recursion (the implicit members of a vector of vectors would recurse per level).
class ColliderChildren : public std::vector<Collider> {
 public:
  using std::vector<Collider>::vector;
  ColliderChildren() = default;
  /// Takes over a plain vector (no copy).
  ColliderChildren(std::vector<Collider>&& children) noexcept;  // NOLINT(google-explicit-constructor)
  /// Deep copy, iterative.
  ColliderChildren(const ColliderChildren& other);
  ColliderChildren(ColliderChildren&& other) noexcept = default;
  /// Deep copy, iterative; the old children are freed iteratively.
  ColliderChildren& operator=(const ColliderChildren& other);
  /// Takes over `other`'s children; the old ones are freed iteratively.
  ColliderChildren& operator=(ColliderChildren&& other) noexcept;
  /// Frees the whole subtree iteratively.
  ~ColliderChildren();
};

/// One collider: what it is, where it is, and (for a bvh) what it holds.
struct Collider {
  ShapeType type = ShapeType::Point;      ///< shape
  std::array<float, 7> params{};          ///< local parameters, the first paramCount(type) are used
  glm::mat4 world{1.0f};                  ///< affine, column-major; a child's composes with its parent's
  std::shared_ptr<const HullShape> hull;  ///< hull only: the local convex hull (shared, immutable)
  // Last: moving a collider from one of its own children (root = std::move(root.children[0])) frees
  // that child when the children are assigned, so no member may be assigned after them.
  ColliderChildren children;  ///< bvh only: the subtrees, owned by value

  [[nodiscard]] static Collider point(glm::vec3 p, const glm::mat4& world = glm::mat4(1.0f));
  [[nodiscard]] static Collider sphere(glm::vec3 centre, float radius, const glm::mat4& world = glm::mat4(1.0f));
  [[nodiscard]] static Collider aabb(glm::vec3 min, glm::vec3 max, const glm::mat4& world = glm::mat4(1.0f));
  [[nodiscard]] static Collider obb(glm::vec3 min, glm::vec3 max, const glm::mat4& world = glm::mat4(1.0f));
  [[nodiscard]] static Collider capsule(glm::vec3 p1, glm::vec3 p2, float radius,
                                        const glm::mat4& world = glm::mat4(1.0f));
  /// A cylinder: cap centres p1, p2 and radius (flat caps; validate: radius > 0, p1 != p2).
  [[nodiscard]] static Collider cylinder(glm::vec3 p1, glm::vec3 p2, float radius,
                                         const glm::mat4& world = glm::mat4(1.0f));
  [[nodiscard]] static Collider bvh(std::vector<Collider> children, const glm::mat4& world = glm::mat4(1.0f));
  /// The convex hull of `points` (buildHull: fw::Error on fewer than 4 distinct, collinear or flat points).
  [[nodiscard]] static Collider convexHull(std::span<const glm::vec3> points, const glm::mat4& world = glm::mat4(1.0f));

  /// The local shape (the type must match, else fw::Error).
  [[nodiscard]] Point asPoint() const;
  [[nodiscard]] Sphere asSphere() const;
  [[nodiscard]] Aabb asAabb() const;
  [[nodiscard]] Obb asObb() const;
  [[nodiscard]] Capsule asCapsule() const;
  [[nodiscard]] const HullShape& asHull() const;
  [[nodiscard]] Cylinder asCylinder() const;
};

/// Throws fw::Error (naming the problem) unless every number is finite, every matrix affine,
/// radii >= 0 (a cylinder's > 0, its ends distinct), boxes have min <= max and every hull has its
/// shape, in the whole tree.
void validate(const Collider& collider);

/// The checked door: true iff the two colliders (closed sets, each placed by its own world matrix)
/// share a point. Symmetric. Validates both first (fw::Error as validate()). Any finite input
/// (world coordinates up to ~1e77 and down to subnormal sizes) gets the right verdict outside the
/// band; bvh trees of any depth are walked with explicit stacks. For many tests of the same
/// colliders, place them once (PlacedCollider::place) and use collides() or collideBatch().
/// @param a, b       the colliders
/// @param algorithm  whose pair tests answer (Algorithm::Robust: ours; Algorithm::Legacy: the course's)
[[nodiscard]] bool collidesWith(const Collider& a, const Collider& b, Algorithm algorithm = Algorithm::Robust);

/// Whether Algorithm::Legacy answers for this collider: the course's shapes only (no hull or cylinder leaf
/// anywhere in the tree); collidesWith(..., Legacy) throws fw::Error on a pair it does not support.
[[nodiscard]] bool legacySupports(const Collider& collider);

/// The float world bounds of a collider (rounded outward so they contain the exact set); a bvh's is
/// the union of its children's; an empty bvh's is Aabb::empty(). Never infinite: finite inputs whose
/// world coordinates leave the float range (|x| > 3.4e38, e.g. params 2e38 under a scale of 3e38)
/// throw fw::Error (float bounds cannot hold them; the pair tests themselves take any finite input).
/// Walks the tree with an explicit stack (any depth).
[[nodiscard]] Aabb worldBounds(const Collider& collider);
/// The same under an explicit world matrix (replacing collider.world).
[[nodiscard]] Aabb worldBounds(const Collider& collider, const glm::dmat4& world);

/// Calls visit(leaf, leafWorld) for every non-bvh leaf of `collider` placed by `world` (replacing
/// collider.world; a child's world composes with its parent's, in double), depth first, children
/// in order. A non-bvh collider is its own one leaf. Unchecked (validate first); any depth.
void forEachLeaf(const Collider& collider, const glm::dmat4& world,
                 const std::function<void(const Collider& leaf, const glm::dmat4& leafWorld)>& visit);

}  // namespace fw::collision
