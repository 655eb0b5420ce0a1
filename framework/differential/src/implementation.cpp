// The built-in implementations behind fw::differential::Implementation.
#include "fw/differential/implementation.hpp"

namespace fw::differential {
namespace {

/// fw::collision's own pair tests.
class Builtin final : public Implementation {
 public:
  Builtin(std::string name, fw::collision::Algorithm impl) : name_(std::move(name)), impl_(impl) {}
  const std::string& name() const override { return name_; }
  std::vector<Answer> answer(std::span<const ColliderPair> pairs) override {
    std::vector<Answer> out;
    out.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
      out.push_back({fw::collision::collidesWith(*a, *b, impl_) ? Outcome::Collides : Outcome::Separate, {}});
    }
    return out;
  }

 private:
  std::string name_;
  fw::collision::Algorithm impl_;
};

}  // namespace

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::Separate: return "separate";
    case Outcome::Collides: return "collides";
    case Outcome::Unsupported: return "unsupported";
    case Outcome::Crashed: return "crash";
    case Outcome::Hung: return "hang";
    case Outcome::Garbage: return "garbage";
  }
  return "?";
}

Answer Implementation::answer(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  const ColliderPair p{&a, &b};
  return answer(std::span<const ColliderPair>(&p, 1)).front();
}

std::vector<Answer> Implementation::answerAll(std::span<const fw::cases::Case> cases) {
  std::vector<ColliderPair> pairs;
  pairs.reserve(cases.size());
  for (const auto& c : cases) pairs.emplace_back(&c.a, &c.b);
  return answer(pairs);
}

std::unique_ptr<Implementation> makeBuiltin(std::string_view name) {
  if (name == "robust") return std::make_unique<Builtin>(std::string(name), fw::collision::Algorithm::Robust);
  if (name == "legacy") return std::make_unique<Builtin>(std::string(name), fw::collision::Algorithm::Legacy);
  return nullptr;
}

}  // namespace fw::differential
