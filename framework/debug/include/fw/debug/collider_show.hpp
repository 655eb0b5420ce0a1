// ColliderShow: the wireframe collider debugger's CPU half. It keeps every collider's shape, world
// matrix, contact state and switches, and one line buffer (LINE_LIST, two vertices per line) in
// which each collider owns one contiguous range; update() rewrites only the ranges of colliders
// that changed and says which vertices it rewrote, so that a GPU copy uploads only those.
// What each shape looks like: docs/debugger.md.
#pragma once

#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/debug/contact_lines.hpp"
#include "fw/debug/line_vertex.hpp"
#include "fw/debug/palette.hpp"
#include "fw/debug/tree_lines.hpp"
#include "fw/debug/wireframes.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace fw::debug {

class LineSink;

/// The line buffer of a set of colliders, rewritten where they change.
///
/// Layout: the tree's boxes first (setTree), then the contacts' lines (setContacts), then collider
/// 0, 1, 2 ... in id order, each a
/// contiguous range (range(id)). When a collider's vertex count changes (shown, hidden, added,
/// removed, a silhouette appearing), everything after it moves and the changed range runs to the end.
/// Note: ids are indices (one slot per id up to the largest): use small dense ids.
class ColliderShow {
 public:
  /// An empty show drawing with `palette`.
  explicit ColliderShow(Palette palette = {});

  /// Adds collider `id` or replaces it (validated as collision::validate, fw::Error; copied).
  void set(std::uint32_t id, const collision::Collider& collider);
  /// Removes collider `id` (nothing when it is absent).
  void remove(std::uint32_t id);
  /// Moves collider `id` (fw::Error unless present): `world` replaces its world matrix (finite and
  /// affine, else fw::Error). An aabb's box is recomputed from the rotated local box.
  void setWorld(std::uint32_t id, const glm::mat4& world);
  /// Colours collider `id` palette.contact (in contact) or palette.free.
  void setContact(std::uint32_t id, bool inContact);
  /// Draws collider `id` in `rgba8` whatever its contact flag, or (nullopt) in the palette's
  /// contact / free colour again (fw::Error unless present; removal forgets it).
  void setColour(std::uint32_t id, std::optional<std::uint32_t> rgba8);
  /// Shows or hides collider `id`.
  void setVisible(std::uint32_t id, bool visible);
  /// Shows or hides every collider of one shape type.
  void setKindVisible(collision::ShapeType kind, bool visible);
  /// The camera position and pixels per radian (viewport height / vertical field of view):
  /// silhouettes and point crosses follow at the next update() when either changed.
  void setView(const glm::vec3& eye, double pixelsPerRadian);
  /// Lines per full circle of spheres and capsules (made even, 4 .. 1024).
  void setSegments(int segments);
  /// Half arm of a point's cross, in pixels.
  void setPointPixels(double pixels);
  /// Threads update() may draw on when many colliders changed (0: every core, the default; 1: the
  /// caller only). The buffer is the same whatever the count (fw::Error when negative).
  void setThreads(int threads);
  /// Replaces the palette (everything is redrawn, the tree too).
  void setPalette(const Palette& palette);
  /// Draws the boxes of a tree (BroadPhase::nodes(), or fromHierarchy's for a bvh collider) whose
  /// depth is in `depths`, the `visited` node indices highlighted (fw::Error as appendTree);
  /// an empty node span removes them.
  void setTree(std::span<const collision::BvhNode> nodes, const DepthRange& depths,
               std::span<const std::uint32_t> visited = {});
  /// Draws these contacts (appendContact: the colliding ones' witness points and normal arrows),
  /// replacing the last ones; an empty span removes them.
  void setContacts(std::span<const collision::Contact> contacts, const ContactStyle& style = {});

  /// Rewrites the lines of what changed since the last update(); returns changed().
  LineRange update();
  /// The vertices the last update() wrote (empty when nothing changed). A buffer that shrank has
  /// no vertex past vertices().size(): the range then ends at the new end.
  [[nodiscard]] LineRange changed() const { return changed_; }
  /// The line buffer as of the last update().
  [[nodiscard]] std::span<const LineVertex> vertices() const { return vertices_; }
  /// Collider `id`'s vertices (empty when absent, hidden or not yet drawn).
  [[nodiscard]] LineRange range(std::uint32_t id) const;
  /// The tree's vertices.
  [[nodiscard]] LineRange treeRange() const { return {ranges_[0].first, frontTree_}; }
  /// The contacts' vertices (right after the tree's).
  [[nodiscard]] LineRange contactRange() const {
    return {ranges_[0].first + frontTree_, ranges_[0].count - frontTree_};
  }

  /// Number of id slots (largest id set + 1).
  [[nodiscard]] std::size_t slots() const { return entries_.size(); }
  /// True when collider `id` is present.
  [[nodiscard]] bool present(std::uint32_t id) const { return id < entries_.size() && entries_[id].present; }
  /// True when collider `id` is shown (its kind may still be hidden).
  [[nodiscard]] bool visible(std::uint32_t id) const { return id < entries_.size() && entries_[id].visible; }
  /// True when collider `id` is marked in contact.
  [[nodiscard]] bool inContact(std::uint32_t id) const { return id < entries_.size() && entries_[id].contact; }
  /// True when colliders of `kind` are shown.
  [[nodiscard]] bool kindVisible(collision::ShapeType kind) const { return kindVisible_[static_cast<int>(kind)]; }
  /// Collider `id` (fw::Error unless present).
  [[nodiscard]] const collision::Collider& collider(std::uint32_t id) const;

 private:
  /// A leaf of a bvh collider: its shape (no children) and its matrix relative to the root.
  struct Leaf {
    collision::Collider shape;
    glm::dmat4 local{1.0};
  };
  struct Entry {
    collision::Collider collider;  // local shape and current world matrix
    glm::dmat4 world{1.0};         // collider.world in double, converted when it is set
    std::vector<Leaf> leaves;      // a bvh's leaves, depth first (placed by world * local)
    bool present = false;
    bool contact = false;
    std::optional<std::uint32_t> colour;  // setColour: drawn in this instead of the palette's
    bool visible = true;
    bool dirty = false;  // listed in dirty_
  };
  /// Lines for one segment whose vertex count changed, kept in a chunk's `lines` until the relayout.
  struct Pending {
    std::size_t segment = 0, first = 0, count = 0;
  };
  /// What one task of update() drew: a run of dirty ids, in id order.
  struct Chunk {
    std::vector<LineVertex> drawn;  // one collider's lines (a LineSink's room: never cut)
    std::vector<LineVertex> lines;  // the lines of its segments whose count changed
    std::vector<Pending> pending;   // those segments, in order, into `lines`
    LineRange changed;              // what it rewrote in place
  };

  /// The entry of `id`, made (with its segment) when absent.
  Entry& slot(std::uint32_t id);
  /// The entry of a present collider, else fw::Error naming `who`.
  Entry& existing(std::uint32_t id, const char* who);
  /// Lists `id` for the next update().
  void markDirty(std::uint32_t id);
  /// Lists every present collider (whose kind `viewOnly` says, if set) for the next update().
  void markAll(bool viewOnly);
  /// Collider `id`'s lines as they should be now, appended to `out`.
  void draw(std::uint32_t id, LineSink& out) const;
  /// Puts `lines` in place of segment `segment`'s: in place when the count is the same, else kept
  /// in `chunk` for the relayout. Chunks of distinct segments may stage at the same time.
  void stage(Chunk& chunk, std::size_t segment, std::span<const LineVertex> lines);
  /// The dirty ids in id order (order_), their flags cleared.
  void takeDirty();
  /// Draws and stages order_ in chunks (in parallel when there are many), then gathers the chunks'
  /// changed ranges and pending segments in segment order.
  void redrawDirty(std::size_t chunkCount);
  /// Rebuilds the buffer from segment `from` on, with the pending lines.
  void relayout(std::size_t from);

  Palette palette_;
  LineStyle style_;  // eye, segments, point size (colour and tag set per collider)
  std::vector<Entry> entries_;
  std::vector<LineRange> ranges_{LineRange{}};  // by segment: 0 the tree, 1 + id collider id
  std::array<bool, collision::kShapeTypeCount> kindVisible_{true, true, true, true, true, true};
  std::vector<std::uint32_t> dirty_;
  bool viewChanged_ = false;
  bool treeDirty_ = false;
  std::vector<collision::BvhNode> treeNodes_;  // what setTree drew, kept to recolour it
  DepthRange treeDepths_;
  std::vector<std::uint32_t> treeVisited_;
  std::vector<LineVertex> treeLines_;
  std::vector<collision::Contact> contacts_;  // what setContacts drew, kept to recolour them
  ContactStyle contactStyle_;
  std::vector<LineVertex> contactLines_, frontLines_;  // frontLines_: the tree's then the contacts'
  std::uint32_t frontTree_ = 0;                        // the tree's vertices in segment 0
  std::vector<LineVertex> vertices_, scratch_;
  std::vector<std::uint32_t> order_;                                 // the dirty ids of this update, in id order
  std::vector<Chunk> chunks_;                                        // chunk 0 also stages the tree
  std::vector<std::pair<std::size_t, const Pending*>> pendingList_;  // (chunk, segment) in segment order
  int threads_ = 0;
  LineRange changed_;
};

}  // namespace fw::debug
