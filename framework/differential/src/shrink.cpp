// Case shrinking (see fw/differential/shrink.hpp).
#include "fw/differential/shrink.hpp"

#include "fw/base/error.hpp"
#include "fw/cases/exact_scale.hpp"

#include <cmath>
#include <compare>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

namespace fw::differential {

using fw::cases::Case;
using fw::collision::Collider;
using fw::collision::ShapeType;

namespace {

/// A node of a tree: the child indices from the root (empty: the root).
using Path = std::vector<std::uint32_t>;

/// Every node of the tree in depth-first pre-order (explicit stack).
std::vector<Path> nodePaths(const Collider& root) {
  std::vector<Path> out;
  std::vector<std::pair<const Collider*, Path>> stack{{&root, {}}};
  while (!stack.empty()) {
    auto [node, path] = std::move(stack.back());
    stack.pop_back();
    for (std::size_t k = node->children.size(); k-- > 0;) {
      Path child = path;
      child.push_back(static_cast<std::uint32_t>(k));
      stack.emplace_back(&node->children[k], std::move(child));
    }
    out.push_back(std::move(path));
  }
  return out;
}

Collider& at(Collider& root, const Path& path) {
  Collider* c = &root;
  for (std::uint32_t k : path) c = &c->children[k];
  return *c;
}

/// The node's world placement: the product of the matrices from the root down to it.
glm::mat4 composedWorld(const Collider& root, const Path& path) {
  const Collider* c = &root;
  glm::mat4 m = root.world;
  for (std::uint32_t k : path) {
    c = &c->children[k];
    m = m * c->world;
  }
  return m;
}

float roundToDigits(float v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, static_cast<double>(v));
  return std::strtof(buf, nullptr);
}

/// How complex a matrix is: 0 identity, 1 translation only, 2 rotation (+ translation), 3 other.
int matrixClass(const glm::mat4& m) {
  const glm::mat3 l(m);
  if (l == glm::mat3(1.0f)) return m[3] == glm::vec4(0, 0, 0, 1) ? 0 : 1;
  const glm::mat3 g = glm::transpose(l) * l;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (std::abs(g[i][j] - (i == j ? 1.0f : 0.0f)) > 1e-6f) return 3;
    }
  }
  return 2;
}

/// The nearest-in-spirit pure rotation: Gram-Schmidt of the columns (a zero column becomes a unit
/// axis), keeping the translation.
glm::mat4 rotationPart(const glm::mat4& m) {
  glm::vec3 c[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < i; ++j) c[i] -= glm::dot(c[i], c[j]) * c[j];
    const float len = glm::length(c[i]);
    if (!(len > 1e-6f)) {
      c[i] = i == 2 ? glm::cross(c[0], c[1]) : glm::vec3(0.0f);
      if (i < 2) c[i][i] = 1.0f;
      for (int j = 0; j < i && i < 2; ++j) c[i] -= glm::dot(c[i], c[j]) * c[j];
      c[i] = glm::normalize(c[i]);
    } else {
      c[i] /= len;
    }
  }
  glm::mat4 out(1.0f);
  for (int i = 0; i < 3; ++i) out[i] = glm::vec4(c[i], 0.0f);
  out[3] = m[3];
  return out;
}

/// The order in which cases count as simpler: fewer shapes, then fewer non-trivial numbers, then
/// simpler matrices, then fewer digits, then smaller magnitudes. Every kept change lowers it, so the
/// search ends at a fixed point where no single change both keeps the failure and simplifies.
struct Rank {
  std::size_t shapes = 0, numbers = 0, matrixClasses = 0, digits = 0;
  double magnitude = 0.0;
  int scaleMagnitude = 0;  ///< |scale|: a case judged nearer unit scale is simpler
  auto operator<=>(const Rank&) const = default;
};

Rank rankOf(const Case& c) {
  const CaseSize size = measure(c);
  Rank r{size.shapes, size.nontrivialNumbers, 0, size.digits, 0.0, std::abs(c.scale)};
  for (const Collider* root : {&c.a, &c.b}) {
    std::vector<const Collider*> stack{root};
    while (!stack.empty()) {
      const Collider* n = stack.back();
      stack.pop_back();
      r.matrixClasses += static_cast<std::size_t>(matrixClass(n->world));
      for (int i = 0; i < fw::collision::paramCount(n->type); ++i)
        r.magnitude += std::abs(n->params[static_cast<std::size_t>(i)]);
      for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 3; ++row) r.magnitude += std::abs(n->world[col][row]);
      }
      for (const Collider& child : n->children) stack.push_back(&child);
    }
  }
  return r;
}

bool isValid(const Case& c) {
  if (!fw::cases::tryApplyScale(c)) return false;  // the scaled pair must stay exact
  try {
    fw::collision::validate(c.a);
    fw::collision::validate(c.b);
    return true;
  } catch (const fw::Error&) {
    return false;
  }
}

/// The greedy search state: the current case, the still-fails check and its budget.
class Shrinker {
 public:
  Shrinker(const Case& c, const StillFails& stillFails, const ShrinkOptions& options)
      : current_(c), stillFails_(stillFails), options_(options) {}

  ShrinkResult run() {
    for (int round = 0; round < 1000 && !exhausted(); ++round) {  // Rank falls every round: a safety cap
      bool progress = structure();
      progress |= shift();
      progress |= matrices();
      progress |= numbers();
      progress |= scale();
      if (!progress) break;
    }
    return {current_, checks_, exhausted()};
  }

 private:
  Case current_;
  const StillFails& stillFails_;
  ShrinkOptions options_;
  std::size_t checks_ = 0;

  bool exhausted() const { return checks_ >= options_.maxChecks; }

  /// Keeps the candidate if it is simpler (Rank), valid and still fails.
  bool tryCase(Case candidate) {
    if (exhausted() || !(rankOf(candidate) < rankOf(current_)) || !isValid(candidate)) return false;
    ++checks_;
    if (!stillFails_(candidate)) return false;
    current_ = std::move(candidate);
    return true;
  }

  /// tryCase on a copy of the current case changed by `edit`.
  bool tryEdit(const std::function<void(Case&)>& edit) {
    Case candidate = current_;
    edit(candidate);
    return tryCase(std::move(candidate));
  }

  /// Runs `step(side, path)` on every node of both sides (a side's paths are taken when its turn
  /// starts: the case may shrink under them); whether any step shrank the case.
  bool anyNode(const std::function<bool(int, const Path&)>& step) {
    bool any = false;
    for (int s = 0; s < 2; ++s) {
      const std::vector<Path> paths = nodePaths(side(current_, s));
      for (const Path& p : paths) any = step(s, p) || any;
    }
    return any;
  }

  static Collider& side(Case& c, int s) { return s == 0 ? c.a : c.b; }

  bool structure() {
    bool any = false;
    for (bool again = true; again && !exhausted();) {
      again = false;
      for (int s = 0; s < 2 && !again; ++s) {
        const Collider& root = side(current_, s);
        const std::vector<Path> paths = nodePaths(root);
        // A leaf instead of the whole shape first (the biggest cut: a deep chain goes in one step),
        // then a subtree (pre-order).
        for (const bool leaves : {true, false}) {
          for (std::size_t i = 1; i < paths.size() && !again; ++i) {
            const Collider& original = at(side(current_, s), paths[i]);
            if ((original.type != ShapeType::Bvh) != leaves) continue;
            again = tryEdit([&](Case& cand) {
              Collider node = original;
              node.world = composedWorld(side(current_, s), paths[i]);
              side(cand, s) = std::move(node);
            });
          }
        }
        // One bvh child fewer; a single-child bvh replaced by its child.
        for (std::size_t i = 0; i < paths.size() && !again; ++i) {
          const Collider& node = at(side(current_, s), paths[i]);
          for (std::size_t k = 0; k < node.children.size() && !again; ++k) {
            again = tryEdit([&](Case& cand) {
              Collider& n = at(side(cand, s), paths[i]);
              n.children.erase(n.children.begin() + static_cast<std::ptrdiff_t>(k));
            });
          }
          if (!again && node.children.size() == 1) {
            again = tryEdit([&](Case& cand) {
              Collider& n = at(side(cand, s), paths[i]);
              Collider child = n.children[0];
              child.world = n.world * child.world;
              n = std::move(child);
            });
          }
        }
      }
      any |= again;
    }
    return any;
  }

  bool shift() {
    bool any = false;
    const glm::vec3 ta(current_.a.world[3]), tb(current_.b.world[3]);
    for (const glm::vec3& t : {ta, tb, 0.5f * (ta + tb)}) {
      for (int digits = 1; digits <= 9; ++digits) {
        const glm::vec3 r(roundToDigits(t.x, digits), roundToDigits(t.y, digits), roundToDigits(t.z, digits));
        if (r == glm::vec3(0.0f)) continue;
        if (tryEdit([&](Case& cand) {
              cand.a.world[3] -= glm::vec4(r, 0.0f);
              cand.b.world[3] -= glm::vec4(r, 0.0f);
            })) {
          any = true;
          break;
        }
      }
    }
    return any;
  }

  bool matrices() {
    return anyNode([&](int s, const Path& p) {
      const glm::mat4 m = at(side(current_, s), p).world;
      const int cls = matrixClass(m);
      glm::mat4 translation(1.0f);
      translation[3] = m[3];
      glm::mat4 noTranslation = m;
      noTranslation[3] = glm::vec4(0, 0, 0, 1);
      const std::pair<glm::mat4, bool> candidates[] = {
          {glm::mat4(1.0f), cls > 0},
          {translation, cls > 1},
          {rotationPart(m), cls > 2},
          {noTranslation, true},
      };
      for (const auto& candidate : candidates) {
        const glm::mat4& w = candidate.first;  // a plain reference: clang 14 cannot capture a structured binding
        if (candidate.second && w != m && tryEdit([&](Case& cand) { at(side(cand, s), p).world = w; })) return true;
      }
      return false;
    });
  }

  /// The scale towards 1: none at all first, then the exponent halved (towards 0) while it still fails.
  bool scale() {
    if (current_.scale != 0 && tryEdit([](Case& cand) { cand.scale = 0; })) return true;
    bool any = false;
    while (current_.scale / 2 != 0 && !exhausted()) {
      const int half = current_.scale / 2;
      if (!tryEdit([&](Case& cand) { cand.scale = half; })) break;
      any = true;
    }
    return any;
  }

  bool numbers() {
    return anyNode([&](int s, const Path& p) {
      bool shrank = false;
      const int nParams = fw::collision::paramCount(at(side(current_, s), p).type);
      for (int slot = 0; slot < nParams + 12; ++slot) {
        const auto ref = [&](Case& c) -> float& {
          Collider& n = at(side(c, s), p);
          return slot < nParams ? n.params[static_cast<std::size_t>(slot)]
                                : n.world[(slot - nParams) / 3][(slot - nParams) % 3];
        };
        const float v = ref(current_);
        const int digits = significantDigits(v);
        // The trivial value first (1 on the matrix diagonal, else 0), then 0, then the fewest digits.
        const bool diagonal = slot >= nParams && (slot - nParams) / 3 == (slot - nParams) % 3;
        std::vector<float> candidates{diagonal ? 1.0f : 0.0f, 0.0f};
        for (int k = 1; k < digits; ++k) candidates.push_back(roundToDigits(v, k));
        for (const float r : candidates) {
          if (r != v && tryEdit([&](Case& cand) { ref(cand) = r; })) {
            shrank = true;
            break;
          }
        }
      }
      return shrank;
    });
  }
};

}  // namespace

int significantDigits(float f) {
  if (f == 0.0f) return 0;
  for (int k = 1; k < 9; ++k) {
    if (roundToDigits(f, k) == f) return k;
  }
  return 9;
}

CaseSize measure(const Case& c) {
  CaseSize size;
  for (const Collider* root : {&c.a, &c.b}) {
    std::vector<const Collider*> stack{root};
    while (!stack.empty()) {
      const Collider* n = stack.back();
      stack.pop_back();
      ++size.shapes;
      const int nParams = fw::collision::paramCount(n->type);
      for (int i = 0; i < nParams; ++i) {
        const float v = n->params[static_cast<std::size_t>(i)];
        size.nontrivialNumbers += v != 0.0f;
        size.digits += static_cast<std::size_t>(significantDigits(v));
      }
      for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 3; ++row) {
          const float v = n->world[col][row];
          size.nontrivialNumbers += v != (col == row ? 1.0f : 0.0f);
          size.digits += static_cast<std::size_t>(significantDigits(v));
        }
      }
      for (const Collider& child : n->children) stack.push_back(&child);
    }
  }
  return size;
}

ShrinkResult shrinkCase(const Case& failing, const StillFails& stillFails, const ShrinkOptions& options) {
  return Shrinker(failing, stillFails, options).run();
}

}  // namespace fw::differential
