// ColliderChildren: the children of a bvh collider, copied and freed one node at a time (an
// explicit stack), so that a tree nested 100,000 levels deep never recurses.
#include "fw/collision/collider.hpp"

#include <utility>
#include <vector>

namespace fw::collision {

namespace {

/// Set while ColliderChildren copies one node: the copy of a Collider then leaves its children
/// empty (they are filled by the copying loop), so no copy constructor nests inside another.
thread_local bool gShallowCopy = false;

/// The children lists under `list`, moved out of their owners before those are destroyed.
void freeIteratively(std::vector<Collider>& list) {
  std::vector<std::vector<Collider>> pending;
  auto takeChildren = [&](std::vector<Collider>& from) {
    for (Collider& c : from) {
      if (!c.children.empty()) pending.push_back(std::move(static_cast<std::vector<Collider>&>(c.children)));
    }
  };
  takeChildren(list);
  while (!pending.empty()) {
    std::vector<Collider> next = std::move(pending.back());
    pending.pop_back();
    takeChildren(next);
    // `next` dies here holding only childless colliders: no nested destruction.
  }
}

/// Deep copy of `src` into the empty `dst`, one node at a time.
void copyIteratively(std::vector<Collider>& dst, const std::vector<Collider>& src) {
  std::vector<std::pair<std::vector<Collider>*, const std::vector<Collider>*>> stack{{&dst, &src}};
  while (!stack.empty()) {
    const auto [to, from] = stack.back();
    stack.pop_back();
    to->reserve(from->size());
    {
      gShallowCopy = true;
      struct Reset {
        ~Reset() { gShallowCopy = false; }
      } reset;
      for (const Collider& c : *from) to->push_back(c);  // every field but the children
    }
    // `to` is complete and never grows again: pointers into its elements stay valid.
    for (std::size_t i = 0; i < from->size(); ++i) {
      if (!(*from)[i].children.empty()) stack.emplace_back(&(*to)[i].children, &(*from)[i].children);
    }
  }
}

}  // namespace

ColliderChildren::ColliderChildren(std::vector<Collider>&& children) noexcept
    : std::vector<Collider>(std::move(children)) {}

ColliderChildren::ColliderChildren(const ColliderChildren& other) : std::vector<Collider>() {
  if (gShallowCopy) return;
  copyIteratively(*this, other);
}

ColliderChildren& ColliderChildren::operator=(const ColliderChildren& other) {
  if (this == &other) return *this;
  ColliderChildren copy(other);
  std::vector<Collider>::swap(copy);
  return *this;  // the old children die in `copy`, iteratively
}

ColliderChildren& ColliderChildren::operator=(ColliderChildren&& other) noexcept {
  if (this == &other) return *this;
  ColliderChildren old(std::move(*this));
  std::vector<Collider>::swap(other);
  return *this;  // the old children die in `old`, iteratively
}

ColliderChildren::~ColliderChildren() { freeIteratively(*this); }

}  // namespace fw::collision
