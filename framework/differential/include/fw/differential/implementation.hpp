// Implementations under test behind one interface: the framework's own pair tests (robust, legacy)
// and plug-ins (plugin:PATH.so, run isolated: fw/plugin/plugin_implementation.hpp). `testbed
// collide`, `testbed pairs`, the shrinker and the tests hold a list of these and never ask which
// kind they are.
#pragma once

#include "fw/cases/cases.hpp"
#include "fw/differential/answer.hpp"

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fw::differential {

/// Something that answers collision pairs.
class Implementation {
 public:
  virtual ~Implementation() = default;
  /// "robust", "legacy" or "plugin:NAME" (NAME from testbed_collider_name, else the file name).
  [[nodiscard]] virtual const std::string& name() const = 0;
  /// One answer per pair, in order; failures are answers, never exceptions.
  [[nodiscard]] virtual std::vector<Answer> answer(std::span<const ColliderPair> pairs) = 0;
  /// One pair.
  [[nodiscard]] Answer answer(const fw::collision::Collider& a, const fw::collision::Collider& b);
  /// One case, answered at its scale (the pair times 2^c.scale: fw/cases/exact_scale.hpp); throws
  /// fw::Error when that scaling is not exact.
  [[nodiscard]] Answer answer(const fw::cases::Case& c);
  /// Every case of a list, in order (batched for plug-ins), each at its scale.
  [[nodiscard]] std::vector<Answer> answerAll(std::span<const fw::cases::Case> cases);

  /// True when contacts() answers: robust, a plug-in with testbed_contact (ABI 2).
  [[nodiscard]] virtual bool hasContacts() const { return false; }
  /// One contact per pair, in order; failures are answers. Without hasContacts() every one is
  /// Unsupported.
  [[nodiscard]] virtual std::vector<ContactAnswer> contacts(std::span<const ColliderPair> pairs);
  /// Every case's contact, answered at its scale and brought back to the pair as written (lengths
  /// and points times 2^-scale, exact), as the contact oracle judges it.
  [[nodiscard]] std::vector<ContactAnswer> contactsAll(std::span<const fw::cases::Case> cases);
  /// One case's contact (as contactsAll).
  [[nodiscard]] ContactAnswer contact(const fw::cases::Case& c);
};

/// Which pairs `ask` answers: `out[i]` is true when neither shape has a hull leaf (which legacy does
/// not know; plug-ins are asked about every pair, src/plugin_implementation.cpp of fw::plugin).
[[nodiscard]] std::vector<bool> knownShapePairs(std::span<const ColliderPair> pairs);

/// The answers of `ask` for the pairs of the course's shapes and the capsule; a pair with a hull
/// leaf is `unsupported` without asking. `ask` gets the other pairs in order, in one call (none when
/// there are none). A is Answer or ContactAnswer.
template <class A, class Ask>
[[nodiscard]] std::vector<A> askKnownShapes(std::span<const ColliderPair> pairs, const A& unsupported, Ask&& ask) {
  const std::vector<bool> known = knownShapePairs(pairs);
  std::vector<ColliderPair> asked;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (known[i]) asked.push_back(pairs[i]);
  std::vector<A> out(pairs.size(), unsupported);
  if (asked.empty()) return out;
  const std::vector<A> answers = ask(std::span<const ColliderPair>(asked));
  for (std::size_t i = 0, k = 0; i < pairs.size() && k < answers.size(); ++i)
    if (known[i]) out[i] = answers[k++];
  return out;
}

/// askKnownShapes for verdicts.
[[nodiscard]] std::vector<Answer> answerKnownShapes(
    std::span<const ColliderPair> pairs, const std::function<std::vector<Answer>(std::span<const ColliderPair>)>& ask);

/// fw::collision's own pair test named `name` ("robust" or "legacy"); nullptr for any other name.
[[nodiscard]] std::unique_ptr<Implementation> makeBuiltin(std::string_view name);

}  // namespace fw::differential
