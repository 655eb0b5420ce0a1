// The built-in implementations behind fw::differential::Implementation.
#include "fw/differential/implementation.hpp"

#include "fw/cases/exact_scale.hpp"

namespace fw::differential {
namespace {

/// fw::collision's own pair tests.
class Builtin final : public Implementation {
 public:
  Builtin(std::string name, fw::collision::Algorithm impl) : name_(std::move(name)), impl_(impl) {}
  const std::string& name() const override { return name_; }
  std::vector<Answer> answer(std::span<const ColliderPair> pairs) override {
    // legacy keeps the course's shapes: a pair with a hull is unsupported there.
    if (impl_ == fw::collision::Algorithm::Legacy)
      return answerKnownShapes(pairs, [this](std::span<const ColliderPair> known) { return verdicts(known); });
    return verdicts(pairs);
  }

 private:
  std::vector<Answer> verdicts(std::span<const ColliderPair> pairs) const {
    std::vector<Answer> out;
    out.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
      out.push_back({fw::collision::collidesWith(*a, *b, impl_) ? Outcome::Collides : Outcome::Separate, {}});
    }
    return out;
  }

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

Answer Implementation::answer(const fw::cases::Case& c) {
  if (c.scale == 0) return answer(c.a, c.b);
  const fw::cases::Case scaled = fw::cases::applyScale(c);
  return answer(scaled.a, scaled.b);
}

std::vector<Answer> Implementation::answerAll(std::span<const fw::cases::Case> cases) {
  // The scaled copies live as long as the call (only cases with a scale are copied).
  std::vector<fw::cases::Case> scaled;
  scaled.reserve(cases.size());
  std::vector<ColliderPair> pairs;
  pairs.reserve(cases.size());
  for (const auto& c : cases) {
    if (c.scale == 0) {
      pairs.emplace_back(&c.a, &c.b);
    } else {
      scaled.push_back(fw::cases::applyScale(c));
      pairs.emplace_back(&scaled.back().a, &scaled.back().b);
    }
  }
  return answer(pairs);
}

std::vector<Answer> answerKnownShapes(std::span<const ColliderPair> pairs,
                                      const std::function<std::vector<Answer>(std::span<const ColliderPair>)>& ask) {
  std::vector<Answer> out(pairs.size(), Answer{Outcome::Unsupported, {}});
  std::vector<ColliderPair> known;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (fw::collision::legacySupports(*pairs[i].first) && fw::collision::legacySupports(*pairs[i].second)) {
      known.push_back(pairs[i]);
      where.push_back(i);
    }
  }
  if (known.empty()) return out;
  const std::vector<Answer> answers = ask(known);
  for (std::size_t k = 0; k < where.size() && k < answers.size(); ++k) out[where[k]] = answers[k];
  return out;
}

std::unique_ptr<Implementation> makeBuiltin(std::string_view name) {
  if (name == "robust") return std::make_unique<Builtin>(std::string(name), fw::collision::Algorithm::Robust);
  if (name == "legacy") return std::make_unique<Builtin>(std::string(name), fw::collision::Algorithm::Legacy);
  return nullptr;
}

}  // namespace fw::differential
