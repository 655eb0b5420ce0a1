// forEachTask: a loop over independent tasks, on TBB's threads where the library was built with it
// (Debian's libtbb-dev, which comes with Embree) and on the caller otherwise. The one place that
// knows how the framework runs work in parallel.
#pragma once

#include <cstddef>
#include <functional>

namespace fw {

/// Runs body(i) for every i in [0, count): on up to `threads` threads (0: every core) when the
/// framework was built with TBB, threads != 1 and count > 1, else in order on the caller. Calls for
/// distinct i may run at the same time; the first exception thrown is rethrown after the others end.
void forEachTask(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

/// True when forEachTask can run tasks in parallel (the framework was built with TBB).
[[nodiscard]] bool parallelTasksAvailable();

}  // namespace fw
