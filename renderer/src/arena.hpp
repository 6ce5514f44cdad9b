#pragma once
// Runs `work` on `threads` TBB threads (0: every core): in the caller's arena when it has that many,
// else in a new one. Making an arena per frame woke and parked the workers every few milliseconds.
#include <tbb/task_arena.h>

namespace mapsim {

template <typename Work>
void run_on_threads(int threads, const Work& work) {
  if (threads > 0 && threads == tbb::this_task_arena::max_concurrency()) {
    work();
  } else {
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute(work);
  }
}

}  // namespace mapsim
