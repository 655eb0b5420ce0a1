// The built-in implementations and the isolated plug-in behind fw::plugin::Implementation.
#include "fw/plugin/implementation.hpp"

#include "fw/base/error.hpp"

namespace fw::plugin {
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

/// A plug-in in its worker process.
class Plugin final : public Implementation {
 public:
  Plugin(const std::string& path, const WorkerOptions& options) : plugin_(path, options), name_("plugin:" + plugin_.name()) {}
  const std::string& name() const override { return name_; }
  std::vector<Answer> answer(std::span<const ColliderPair> pairs) override { return plugin_.answer(pairs); }

 private:
  IsolatedPlugin plugin_;
  std::string name_;
};

}  // namespace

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

std::unique_ptr<Implementation> makeImplementation(const std::string& spec, const WorkerOptions& options) {
  if (spec == "robust") return std::make_unique<Builtin>(spec, fw::collision::Algorithm::Robust);
  if (spec == "legacy") return std::make_unique<Builtin>(spec, fw::collision::Algorithm::Legacy);
  constexpr std::string_view kPrefix = "plugin:";
  if (spec.starts_with(kPrefix) && spec.size() > kPrefix.size()) {
    return std::make_unique<Plugin>(spec.substr(kPrefix.size()), options);
  }
  throw fw::Error("--impl " + spec + ": expected robust, legacy or plugin:PATH.so");
}

}  // namespace fw::plugin
