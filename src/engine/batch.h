#pragma once
/// The evaluation engine: evaluate a batch of n independent points, i = 0..n−1, and keep what each
/// gave in its own slot. The one place threads start (the thread backend, OpenMP); a cluster
/// backend will be the second implementation of the same contract, so every analysis that runs
/// independent evaluations (campaign cases, search screening and polish starts, boundary points,
/// verification runs) calls RunBatch and nothing else.
///
/// Contract:
///  - Determinism: evaluation i writes only slot i of the caller's pre-sized results, so results
///    are identical for any thread count and completion order.
///  - Failures are data: an exception thrown by evaluation i is caught inside the worker (one
///    escaping an OpenMP region would terminate the program) and returned as status i.
///  - Progress: `on_finished(i)` is called once per evaluation that ran, serialised (never two at
///    once), in completion order; it may set the cancellation flag.
///  - Cancellation: once `*cancel` is true, evaluations not yet started are skipped (status
///    kSkipped); those already running finish.
///  - Nesting: a batch of one point, or on one thread, runs inline on the calling thread (no
///    parallel region), so an evaluation that itself runs a batch keeps the threads.
#include <atomic>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace tumbledock::engine {

struct BatchOptions {
  int threads = 1;                              ///< worker threads (< 1 counts as 1)
  std::function<void(long index)> on_finished;  ///< serialised; see the contract above
  std::atomic<bool>* cancel = nullptr;          ///< optional cancellation flag
};

struct EvaluationStatus {
  enum class State { kDone, kFailed, kSkipped };
  State state = State::kSkipped;
  std::string message;           ///< kFailed: the exception's message (never empty)
  std::exception_ptr exception;  ///< kFailed: the exception itself (to rethrow a bug)
  bool Done() const { return state == State::kDone; }
  bool Failed() const { return state == State::kFailed; }
};

/// Calls evaluate(i) for i = 0..n−1 (dynamic schedule: evaluations differ a lot in cost) and
/// returns the status of each. An exception thrown by on_finished is rethrown after the batch.
std::vector<EvaluationStatus> RunBatch(long n, const std::function<void(long index)>& evaluate,
                                       const BatchOptions& options = {});

/// Rethrows the exception of the first failed evaluation among the first `count` (all: −1).
/// For callers where a failure is a bug or a configuration error, not a result.
void RethrowFirstFailure(const std::vector<EvaluationStatus>& statuses, long count = -1);

}  // namespace tumbledock::engine
