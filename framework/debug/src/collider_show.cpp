// ColliderShow: per-collider state, dirty lists and the in-place / relayout rewrite of the line
// buffer (docs/debugger.md, "Updates").
#include "fw/debug/collider_show.hpp"

#include "fw/base/error.hpp"
#include "fw/base/tasks.hpp"
#include "fw/collision/placed.hpp"

#include "circle.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>

namespace fw::debug {

static_assert(offsetof(LineStyle, tag) == offsetof(LineStyle, rgba8) + 4, "draw() stores colour and tag as one word");

namespace {

/// True for shapes whose lines depend on the eye (silhouettes, constant-size crosses).
bool viewDependent(collision::ShapeType type) {
  return type == collision::ShapeType::Point || type == collision::ShapeType::Sphere ||
         type == collision::ShapeType::Capsule || type == collision::ShapeType::Cylinder ||
         type == collision::ShapeType::Bvh;
}

/// True when `m` is finite with last row 0 0 0 1: what collision::validate asks of a world matrix
/// (checked here without building a collider; validate names the problem otherwise).
bool finiteAffine(const glm::mat4& m) {
  bool finite = true;
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) finite &= std::isfinite(m[col][row]);
  }
  return finite && m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
}

}  // namespace

ColliderShow::ColliderShow(Palette palette) : palette_(std::move(palette)) {}

ColliderShow::Entry& ColliderShow::slot(std::uint32_t id) {
  if (id >= entries_.size()) {
    entries_.resize(static_cast<std::size_t>(id) + 1);
    ranges_.resize(entries_.size() + 1, LineRange{static_cast<std::uint32_t>(vertices_.size()), 0});
  }
  return entries_[id];
}

ColliderShow::Entry& ColliderShow::existing(std::uint32_t id, const char* who) {
  if (!present(id)) throw fw::Error(std::string("ColliderShow::") + who + ": no collider " + std::to_string(id));
  return entries_[id];
}

void ColliderShow::markDirty(std::uint32_t id) {
  Entry& e = entries_[id];
  if (e.dirty) return;
  e.dirty = true;
  dirty_.push_back(id);
}

void ColliderShow::markAll(bool viewOnly) {
  for (std::uint32_t id = 0; id < entries_.size(); ++id) {
    const Entry& e = entries_[id];
    if (e.present && (!viewOnly || viewDependent(e.collider.type))) markDirty(id);
  }
}

void ColliderShow::set(std::uint32_t id, const collision::Collider& collider) {
  collision::validate(collider);
  Entry& e = slot(id);
  e.collider = collider;
  e.world = glm::dmat4(collider.world);
  e.present = true;
  e.leaves.clear();
  if (collider.type == collision::ShapeType::Bvh) {
    // The leaves depth first, each placed relative to the bvh's own world as the collision module
    // composes them, so that setWorld() moves them all.
    collision::forEachLeaf(collider, glm::dmat4(1.0), [&](const collision::Collider& leaf, const glm::dmat4& local) {
      e.leaves.push_back(Leaf{collision::Collider{leaf.type, leaf.params, glm::mat4(1.0f), leaf.hull, {}}, local});
    });
  }
  markDirty(id);
}

void ColliderShow::remove(std::uint32_t id) {
  if (!present(id)) return;
  Entry& e = entries_[id];
  e.present = false;
  e.contact = false;
  e.colour.reset();
  e.collider = collision::Collider{};
  e.leaves.clear();
  markDirty(id);
}

void ColliderShow::setWorld(std::uint32_t id, const glm::mat4& world) {
  Entry& e = existing(id, "setWorld");
  if (!finiteAffine(world)) collision::validate(collision::Collider::point(glm::vec3(0.0f), world));  // its message
  e.collider.world = world;
  e.world = glm::dmat4(world);
  markDirty(id);
}

void ColliderShow::setContact(std::uint32_t id, bool inContact) {
  Entry& e = existing(id, "setContact");
  if (e.contact == inContact) return;
  e.contact = inContact;
  markDirty(id);
}

void ColliderShow::setColour(std::uint32_t id, std::optional<std::uint32_t> rgba8) {
  Entry& e = existing(id, "setColour");
  if (e.colour == rgba8) return;
  e.colour = rgba8;
  markDirty(id);
}

void ColliderShow::setVisible(std::uint32_t id, bool visible) {
  Entry& e = existing(id, "setVisible");
  if (e.visible == visible) return;
  e.visible = visible;
  markDirty(id);
}

void ColliderShow::setKindVisible(collision::ShapeType kind, bool visible) {
  bool& shown = kindVisible_[static_cast<int>(kind)];
  if (shown == visible) return;
  shown = visible;
  for (std::uint32_t id = 0; id < entries_.size(); ++id) {
    if (entries_[id].present && entries_[id].collider.type == kind) markDirty(id);
  }
}

void ColliderShow::setView(const glm::vec3& eye, double pixelsPerRadian) {
  const glm::dvec3 e(eye);
  if (e == style_.eye && pixelsPerRadian == style_.pixelsPerRadian) return;
  style_.eye = e;
  style_.pixelsPerRadian = pixelsPerRadian;
  viewChanged_ = true;
}

void ColliderShow::setSegments(int segments) {
  if (segments == style_.segments) return;
  style_.segments = segments;
  viewChanged_ = true;  // the circles are among the view-dependent shapes
}

void ColliderShow::setPointPixels(double pixels) {
  if (pixels == style_.pointPixels) return;
  style_.pointPixels = pixels;
  viewChanged_ = true;
}

void ColliderShow::setPalette(const Palette& palette) {
  palette_ = palette;
  markAll(false);
  treeLines_.clear();
  appendTree(treeLines_, treeNodes_, palette_, treeDepths_, treeVisited_);  // checked when set
  contactLines_.clear();
  for (const collision::Contact& c : contacts_) appendContact(contactLines_, c, palette_, contactStyle_);
  treeDirty_ = true;
}

void ColliderShow::setContacts(std::span<const collision::Contact> contacts, const ContactStyle& style) {
  contacts_.assign(contacts.begin(), contacts.end());
  contactStyle_ = style;
  contactLines_.clear();
  for (const collision::Contact& c : contacts_) appendContact(contactLines_, c, palette_, contactStyle_);
  treeDirty_ = true;  // segment 0 holds both
}

void ColliderShow::setTree(std::span<const collision::BvhNode> nodes, const DepthRange& depths,
                           std::span<const std::uint32_t> visited) {
  std::vector<LineVertex> lines;
  appendTree(lines, nodes, palette_, depths, visited);  // throws before anything changes
  treeLines_ = std::move(lines);
  treeNodes_.assign(nodes.begin(), nodes.end());
  treeDepths_ = depths;
  treeVisited_.assign(visited.begin(), visited.end());
  treeDirty_ = true;
}

LineRange ColliderShow::range(std::uint32_t id) const {
  return id < entries_.size() ? ranges_[static_cast<std::size_t>(id) + 1] : LineRange{};
}

const collision::Collider& ColliderShow::collider(std::uint32_t id) const {
  if (!present(id)) throw fw::Error("ColliderShow::collider: no collider " + std::to_string(id));
  return entries_[id].collider;
}

void ColliderShow::draw(std::uint32_t id, LineSink& out) const {
  const Entry& e = entries_[id];
  if (!e.present || !e.visible || !kindVisible(e.collider.type)) return;
  LineStyle style = style_;
  // Note: colour and tag in one 8-byte store, as the writers read them in one 8-byte load (two
  // 4-byte stores would not forward to it: the load would wait for both to reach the cache).
  const std::uint32_t colour = e.colour ? *e.colour : e.contact ? palette_.contact : palette_.free;
  const std::uint64_t colourTag = (static_cast<std::uint64_t>(id) << 32) | colour;
  std::memcpy(&style.rgba8, &colourTag, sizeof colourTag);
  if (e.collider.type != collision::ShapeType::Bvh) {
    appendShape(out, e.collider, e.world, style);
    return;
  }
  for (const Leaf& leaf : e.leaves) appendShape(out, leaf.shape, e.world * leaf.local, style);
}

void ColliderShow::stage(Chunk& chunk, std::size_t segment, std::span<const LineVertex> lines) {
  const LineRange& r = ranges_[segment];
  if (lines.size() == r.count) {
    if (!lines.empty()) std::memcpy(vertices_.data() + r.first, lines.data(), lines.size_bytes());
    chunk.changed = chunk.changed.unite(r);
    return;
  }
  chunk.pending.push_back({segment, chunk.lines.size(), lines.size()});
  chunk.lines.insert(chunk.lines.end(), lines.begin(), lines.end());
}

void ColliderShow::relayout(std::size_t from) {
  const std::uint32_t start = ranges_[from].first;
  scratch_.clear();
  std::size_t next = 0;  // pendingList_ is in segment order
  for (std::size_t s = from; s < ranges_.size(); ++s) {
    LineRange& r = ranges_[s];
    const LineVertex* src = vertices_.data() + r.first;
    std::size_t count = r.count;
    if (next < pendingList_.size() && pendingList_[next].second->segment == s) {
      const auto [chunk, pending] = pendingList_[next++];
      src = chunks_[chunk].lines.data() + pending->first;
      count = pending->count;
    }
    r = {static_cast<std::uint32_t>(start + scratch_.size()), static_cast<std::uint32_t>(count)};
    scratch_.insert(scratch_.end(), src, src + count);
  }
  vertices_.resize(start);
  vertices_.insert(vertices_.end(), scratch_.begin(), scratch_.end());
  // Everything from the first moved vertex to the new end is new (in-place writes before the
  // relayout past `start` moved with it; a shrunk buffer has nothing past its end).
  const std::uint32_t lo = changed_.empty() ? start : std::min(changed_.first, start);
  changed_ = {lo, static_cast<std::uint32_t>(vertices_.size() - lo)};
}

void ColliderShow::setThreads(int threads) {
  if (threads < 0)
    throw fw::Error("ColliderShow::setThreads: expected 0 (every core) or more, got " + std::to_string(threads));
  threads_ = threads;
}

void ColliderShow::takeDirty() {
  order_.clear();
  // Many dirty colliders are found by a walk in id order, a few are sorted.
  if (dirty_.size() * 8 > entries_.size()) {
    for (std::uint32_t id = 0; id < entries_.size(); ++id) {
      if (entries_[id].dirty) order_.push_back(id);
    }
  } else {
    order_ = dirty_;
    std::sort(order_.begin(), order_.end());
  }
  for (const std::uint32_t id : order_) entries_[id].dirty = false;
  dirty_.clear();
}

void ColliderShow::redrawDirty(std::size_t chunkCount) {
  // Each chunk draws a contiguous run of order_ and writes only its own segments' ranges in place,
  // so that chunks run at the same time and gather in segment order: the buffer is the same for
  // every chunk count.
  forEachTask(chunkCount, chunkCount > 1 ? threads_ : 1, [&](std::size_t c) {
    Chunk& chunk = chunks_[c];
    const std::size_t lo = order_.size() * c / chunkCount, hi = order_.size() * (c + 1) / chunkCount;
    for (std::size_t k = lo; k < hi; ++k) {
      LineSink sink(chunk.drawn, 0);
      draw(order_[k], sink);
      stage(chunk, static_cast<std::size_t>(order_[k]) + 1, sink.written());
    }
  });
  for (std::size_t c = 0; c < chunkCount; ++c) {
    changed_ = changed_.unite(chunks_[c].changed);
    for (const Pending& p : chunks_[c].pending) pendingList_.emplace_back(c, &p);
  }
}

LineRange ColliderShow::update() {
  // Note: a chunk of fewer colliders than this costs more in task switching than it saves.
  constexpr std::size_t kCollidersPerChunk = 256, kMaxChunks = 64;
  if (viewChanged_) markAll(true);
  viewChanged_ = false;
  changed_ = {};
  pendingList_.clear();
  takeDirty();
  const std::size_t chunkCount = std::clamp<std::size_t>(order_.size() / kCollidersPerChunk, 1, kMaxChunks);
  if (chunks_.size() < chunkCount) chunks_.resize(chunkCount);
  for (std::size_t c = 0; c < chunkCount; ++c) {
    chunks_[c].lines.clear();
    chunks_[c].pending.clear();
    chunks_[c].changed = {};
  }
  if (treeDirty_) {  // segment 0 first: the order holds
    frontLines_.assign(treeLines_.begin(), treeLines_.end());
    frontLines_.insert(frontLines_.end(), contactLines_.begin(), contactLines_.end());
    frontTree_ = static_cast<std::uint32_t>(treeLines_.size());
    stage(chunks_[0], 0, frontLines_);
  }
  treeDirty_ = false;
  redrawDirty(chunkCount);
  if (!pendingList_.empty()) relayout(pendingList_.front().second->segment);
  return changed_;
}

}  // namespace fw::debug
