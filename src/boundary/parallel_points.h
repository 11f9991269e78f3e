#pragma once
/// Runs independent point tasks (one boundary point = a root search of worst-case searches) on
/// OpenMP threads. Determinism: task i writes only its own slot of the caller's pre-sized results,
/// so the results do not depend on the thread count or the completion order. An exception a task
/// throws is caught inside the parallel region (one escaping it would terminate the program) and
/// returned as that task's message.
#include <functional>
#include <string>
#include <vector>

namespace tumbledock::boundary {

/// Calls task(i) for i = 0..n−1 (dynamic schedule: points differ a lot in cost). `done(count)` is
/// called, serialised, after each finished task. Returns per task "" or the exception's message.
std::vector<std::string> RunTasks(long n, int threads, const std::function<void(long)>& task,
                                  const std::function<void(long)>& done = {});

}  // namespace tumbledock::boundary
