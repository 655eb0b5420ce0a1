// forEachTask over TBB (a task arena of the thread count asked), or a plain loop without it.
#include "fw/base/tasks.hpp"

#if FW_HAVE_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace fw {

void forEachTask(std::size_t count, int threads, const std::function<void(std::size_t)>& body) {
#if FW_HAVE_TBB
  if (threads != 1 && count > 1) {
    tbb::task_arena arena(threads <= 0 ? tbb::task_arena::automatic : threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
      });
    });
    return;
  }
#else
  (void)threads;
#endif
  for (std::size_t i = 0; i < count; ++i) body(i);
}

bool parallelTasksAvailable() {
#if FW_HAVE_TBB
  return true;
#else
  return false;
#endif
}

}  // namespace fw
