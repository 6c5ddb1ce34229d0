// One way to run independent tasks in parallel (docs/architecture.md, "Parallel work").
// parallel_for(n, threads, body) calls body(i) for i = 0..n-1 on up to `threads` threads
// (0: all cores). Tasks are handed out one index at a time, so results written by index do not
// depend on the thread count. The first exception thrown by a task is rethrown on the calling
// thread once all threads have stopped; the remaining tasks are not started. Before each task it
// checks for an interruption (core/interrupt.hpp), so a long parallel loop stops within a task.
#pragma once

#include <cstddef>
#include <functional>

namespace workability {

/// Threads to use for `tasks` tasks: `requested` (0: hardware concurrency), at most `tasks`, at least 1.
[[nodiscard]] int thread_count(int requested, std::size_t tasks);

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body);

}  // namespace workability
