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
///  - Ranks (engine/ranks.h): in an MPI run, a batch whose caller gives a codec is spread over
///    the ranks — rank 0 hands out chunks of indices as ranks finish (dynamic: runs differ 10× in
///    cost), each rank evaluates its chunks on its threads, codec.save turns a slot into bytes and
///    codec.load puts them into the same slot on every other rank, so after the batch every rank
///    holds every slot, exactly as one process would. on_finished is called on rank 0 as results
///    arrive (completion order), on the other ranks once per evaluation after the batch (index
///    order). A failed evaluation's exception crosses ranks as its message (std::runtime_error).
///    A batch without a codec, and any batch inside a distributed evaluation, runs on each rank
///    alone (every rank computes it: the same numbers, no speed-up).
#include <atomic>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace tumbledock::engine {

/// How evaluation i's result crosses ranks (see Ranks above): its slot as bytes and back. Both
/// are called on the thread that called RunBatch, never concurrently.
struct BatchCodec {
  std::function<std::string(long index)> save;
  std::function<void(long index, const std::string& bytes)> load;
};

struct BatchOptions {
  int threads = 1;                              ///< worker threads (< 1 counts as 1)
  const BatchCodec* codec = nullptr;            ///< optional: spreads the batch over MPI ranks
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
