// The shape layout of plug-in ABI version 1 (include/testbed/collider_plugin.h before version 2 added
// points / point_count): what a version 1 plug-in was compiled against, and the conversion of a
// version 2 tree to it. Private to fw::plugin (Library hands these to a version 1 plug-in).
#pragma once

#include "testbed/collider_plugin.h"

#include <cstdint>
#include <vector>

namespace fw::plugin::detail {

/// testbed_shape as ABI version 1 laid it out (the same members, without points and point_count).
struct ShapeV1 {
  int type;                   ///< TESTBED_SHAPE_POINT ... TESTBED_SHAPE_BVH
  float params[7];            ///< as in version 2
  float world[16];            ///< as in version 2
  const ShapeV1* children;    ///< bvh: its children
  unsigned long child_count;  ///< bvh: how many
};

/// A version 2 tree copied to the version 1 layout (breadth-first, children consecutive).
class TreeV1 {
 public:
  /// Copies the tree under root with an explicit queue; supported() is false when it holds a type
  /// version 1 does not know (hull, cylinder), and the copy is then empty.
  explicit TreeV1(const testbed_shape* root);
  TreeV1(const TreeV1&) = delete;
  TreeV1& operator=(const TreeV1&) = delete;
  TreeV1(TreeV1&&) noexcept = default;
  TreeV1& operator=(TreeV1&&) noexcept = default;

  /// False when a node's type is newer than version 1.
  [[nodiscard]] bool supported() const { return !nodes_.empty(); }
  /// The root (valid while this lives; only when supported()).
  [[nodiscard]] const ShapeV1* root() const { return nodes_.data(); }

 private:
  std::vector<ShapeV1> nodes_;
};

}  // namespace fw::plugin::detail
