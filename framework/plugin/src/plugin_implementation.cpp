// The isolated plug-in behind fw::differential::Implementation (see fw/plugin/plugin_implementation.hpp).
#include "fw/plugin/plugin_implementation.hpp"

#include "fw/base/error.hpp"

#include <string_view>

namespace fw::plugin {
namespace {

using fw::differential::Answer;
using fw::differential::ColliderPair;

/// A plug-in in its worker process.
class Plugin final : public fw::differential::Implementation {
 public:
  Plugin(const std::string& path, const WorkerOptions& options)
      : plugin_(path, options), name_("plugin:" + plugin_.name()) {}
  const std::string& name() const override { return name_; }
  // Every pair is asked, hulls too (their points in the ABI's `points`): a version 1 plug-in's
  // Library answers a pair with a hull Unsupported without calling it (src/library.cpp).
  std::vector<Answer> answer(std::span<const ColliderPair> pairs) override { return plugin_.answer(pairs); }
  bool hasContacts() const override { return plugin_.hasContact(); }
  std::vector<fw::differential::ContactAnswer> contacts(std::span<const ColliderPair> pairs) override {
    return plugin_.contacts(pairs);
  }

 private:
  IsolatedPlugin plugin_;
  std::string name_;
};

}  // namespace

std::unique_ptr<fw::differential::Implementation> makeImplementation(const std::string& spec,
                                                                     const WorkerOptions& options) {
  if (auto builtin = fw::differential::makeBuiltin(spec)) return builtin;
  constexpr std::string_view kPrefix = "plugin:";
  if (spec.starts_with(kPrefix) && spec.size() > kPrefix.size())
    return std::make_unique<Plugin>(spec.substr(kPrefix.size()), options);
  throw fw::Error("--impl " + spec + ": expected robust, legacy or plugin:PATH.so");
}

}  // namespace fw::plugin
