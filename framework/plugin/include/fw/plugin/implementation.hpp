// Implementations under test behind one interface: the framework's own pair tests (robust, legacy)
// and plug-ins (plugin:PATH.so, run isolated). `testbed collide`, `testbed pairs`, the shrinker and
// the tests hold a list of these and never ask which kind they are.
#pragma once

#include "fw/cases/cases.hpp"
#include "fw/plugin/plugin.hpp"

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fw::plugin {

/// A pair of colliders to answer (not owned).
using ColliderPair = std::pair<const fw::collision::Collider*, const fw::collision::Collider*>;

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
  /// One case.
  [[nodiscard]] Answer answer(const fw::cases::Case& c) { return answer(c.a, c.b); }
  /// Every case of a list, in order (batched for plug-ins).
  [[nodiscard]] std::vector<Answer> answerAll(std::span<const fw::cases::Case> cases);
};

/// Parses an --impl value: "robust", "legacy" or "plugin:PATH" (a plug-in is started at once, so a
/// broken one is reported here). Throws fw::Error for anything else or a plug-in that does not load.
[[nodiscard]] std::unique_ptr<Implementation> makeImplementation(const std::string& spec, const WorkerOptions& options = {});

}  // namespace fw::plugin
