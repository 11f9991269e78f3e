#include "engine/batch.h"

#include <omp.h>

#include <algorithm>
#include <mutex>

#include "engine/batch_internal.h"

namespace tumbledock::engine {
namespace {

void Evaluate(long i, const std::function<void(long)>& evaluate, EvaluationStatus* status) {
  try {
    evaluate(i);
    status->state = EvaluationStatus::State::kDone;
  } catch (const std::exception& e) {
    status->state = EvaluationStatus::State::kFailed;
    status->message = e.what();
    if (status->message.empty()) status->message = "exception without a message";
    status->exception = std::current_exception();
  } catch (...) {
    status->state = EvaluationStatus::State::kFailed;
    status->message = "unknown exception";
    status->exception = std::current_exception();
  }
}

}  // namespace

namespace internal {

void EvaluateRange(long first, long count, const std::function<void(long)>& evaluate, int threads,
                   std::atomic<bool>* cancel, std::vector<EvaluationStatus>* statuses) {
  const auto run_one = [&](long i) {
    if (cancel != nullptr && cancel->load()) return;
    Evaluate(i, evaluate, &(*statuses)[static_cast<std::size_t>(i)]);
  };
  if (threads <= 1 || count <= 1) {
    for (long i = first; i < first + count; ++i) run_one(i);
  } else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long i = first; i < first + count; ++i) run_one(i);
  }
}

}  // namespace internal

std::vector<EvaluationStatus> RunBatch(long n, const std::function<void(long)>& evaluate,
                                       const BatchOptions& options) {
  if (internal::SpreadOverRanks(n, options)) return internal::DistributedBatch(n, evaluate, options);
  std::vector<EvaluationStatus> statuses(static_cast<std::size_t>(n > 0 ? n : 0));
  std::mutex finished_mutex;
  std::exception_ptr observer_error;
  const auto run_one = [&](long i) {
    if (options.cancel != nullptr && options.cancel->load()) return;
    Evaluate(i, evaluate, &statuses[static_cast<std::size_t>(i)]);
    if (!options.on_finished) return;
    const std::lock_guard<std::mutex> lock(finished_mutex);
    if (observer_error) return;
    try {
      options.on_finished(i);
    } catch (...) {
      observer_error = std::current_exception();
      if (options.cancel != nullptr) options.cancel->store(true);
    }
  };
  const int threads = options.threads > 1 ? options.threads : 1;
  if (threads == 1 || n <= 1) {
    for (long i = 0; i < n; ++i) run_one(i);
  } else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long i = 0; i < n; ++i) run_one(i);
  }
  if (observer_error) std::rethrow_exception(observer_error);
  return statuses;
}

void RethrowFirstFailure(const std::vector<EvaluationStatus>& statuses, long count) {
  const std::size_t end = count < 0 ? statuses.size()
                                    : std::min(statuses.size(), static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < end; ++i) {
    if (statuses[i].Failed()) std::rethrow_exception(statuses[i].exception);
  }
}

}  // namespace tumbledock::engine
