// The parser of an --impl value, the one place that knows all three kinds of
// fw::differential::Implementation: robust, legacy and a plug-in in its worker process (plugin:PATH).
#pragma once

#include "fw/differential/implementation.hpp"
#include "fw/plugin/plugin.hpp"

#include <memory>
#include <string>

namespace fw::plugin {

/// Parses an --impl value: "robust", "legacy" or "plugin:PATH" (a plug-in is started at once, so a
/// broken one is reported here). Throws fw::Error for anything else or a plug-in that does not load.
[[nodiscard]] std::unique_ptr<fw::differential::Implementation> makeImplementation(const std::string& spec,
                                                                                   const WorkerOptions& options = {});

}  // namespace fw::plugin
