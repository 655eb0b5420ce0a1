// The SHAPE params layout of docs/formats.md ("Collision case format"), in one place: where each quantity
// sits in Collider::params, and one table row per shape type (name, count, field list, which
// entry is a radius, whether the params are a box). Collider's factories (Collider::sphere, ...)
// and typed views (asSphere, ...) are implemented over these constants (src/shape_layout.cpp),
// and the codec (shape_codec.hpp), the oracle and the case generator read and write params
// through them, never through bare positions.
#pragma once

#include "fw/collision/collider.hpp"

#include <string_view>

namespace fw::collision {

/// Positions in Collider::params.
namespace param {
inline constexpr int kPoint = 0;           ///< point [x,y,z]: the position
inline constexpr int kSphereCentre = 0;    ///< sphere [x,y,z,r]: the centre
inline constexpr int kSphereRadius = 3;    ///< sphere: the radius
inline constexpr int kBoxMin = 0;          ///< aabb / obb [xmin,ymin,zmin,xmax,ymax,zmax]: the lower corner
inline constexpr int kBoxMax = 3;          ///< aabb / obb: the upper corner
inline constexpr int kCapsuleP1 = 0;       ///< capsule [x1,y1,z1,x2,y2,z2,r]: the first segment end
inline constexpr int kCapsuleP2 = 3;       ///< capsule: the second segment end
inline constexpr int kCapsuleRadius = 6;   ///< capsule: the radius
inline constexpr int kCylinderP1 = 0;      ///< cylinder [x1,y1,z1,x2,y2,z2,r]: the first cap's centre
inline constexpr int kCylinderP2 = 3;      ///< cylinder: the second cap's centre
inline constexpr int kCylinderRadius = 6;  ///< cylinder: the radius
}  // namespace param

/// One row of the layout table.
struct ShapeLayout {
  ShapeType type;           ///< the row's type
  std::string_view name;    ///< lower-case name in files: "sphere"
  std::string_view title;   ///< as error messages list the types: "Sphere", "AABB"
  int count;                ///< how many params
  std::string_view fields;  ///< "[x,y,z,r]" ("" for bvh and hull)
  int radius;               ///< index of the radius in params, -1 if none
  bool box;                 ///< params are [min xyz, max xyz] (aabb, obb)
};

/// The row of `type`.
[[nodiscard]] const ShapeLayout& shapeLayout(ShapeType type);

}  // namespace fw::collision
