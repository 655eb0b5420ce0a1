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
  bool hasContacts() const override { return impl_ == fw::collision::Algorithm::Robust; }
  std::vector<ContactAnswer> contacts(std::span<const ColliderPair> pairs) override {
    if (!hasContacts()) return Implementation::contacts(pairs);
    std::vector<ContactAnswer> out;
    out.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
      const fw::collision::Contact c = fw::collision::contact(*a, *b);
      out.push_back({{c.overlap ? Outcome::Collides : Outcome::Separate, {}}, c});
    }
    return out;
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

/// The pairs an implementation answers for a list of cases, each at its scale (the scaled copies,
/// only of cases with a scale, live here).
struct PairsAtScale {
  explicit PairsAtScale(std::span<const fw::cases::Case> cases) {
    scaled.reserve(cases.size());  // no reallocation: the pairs point into it
    pairs.reserve(cases.size());
    for (const auto& c : cases) {
      if (c.scale == 0) {
        pairs.emplace_back(&c.a, &c.b);
      } else {
        scaled.push_back(fw::cases::applyScale(c));
        pairs.emplace_back(&scaled.back().a, &scaled.back().b);
      }
    }
  }
  std::vector<fw::cases::Case> scaled;
  std::vector<ColliderPair> pairs;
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
  return answer(PairsAtScale(cases).pairs);
}

std::vector<ContactAnswer> Implementation::contacts(std::span<const ColliderPair> pairs) {
  return std::vector<ContactAnswer>(pairs.size(), ContactAnswer{{Outcome::Unsupported, {}}, {}});
}

std::vector<ContactAnswer> Implementation::contactsAll(std::span<const fw::cases::Case> cases) {
  std::vector<ContactAnswer> out = contacts(PairsAtScale(cases).pairs);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].contact = fw::cases::atUnitScale(out[i].contact, cases[i].scale);
  return out;
}

ContactAnswer Implementation::contact(const fw::cases::Case& c) { return contactsAll(std::span(&c, 1)).front(); }

std::vector<bool> knownShapePairs(std::span<const ColliderPair> pairs) {
  std::vector<bool> out(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    out[i] = fw::collision::legacySupports(*pairs[i].first) && fw::collision::legacySupports(*pairs[i].second);
  return out;
}

std::vector<Answer> answerKnownShapes(std::span<const ColliderPair> pairs,
                                      const std::function<std::vector<Answer>(std::span<const ColliderPair>)>& ask) {
  return askKnownShapes(pairs, Answer{Outcome::Unsupported, {}}, ask);
}

std::unique_ptr<Implementation> makeBuiltin(std::string_view name) {
  if (name == "robust") return std::make_unique<Builtin>(std::string(name), fw::collision::Algorithm::Robust);
  if (name == "legacy") return std::make_unique<Builtin>(std::string(name), fw::collision::Algorithm::Legacy);
  return nullptr;
}

}  // namespace fw::differential
