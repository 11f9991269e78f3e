#pragma once
// Between the engine's thread backend (batch.cpp) and its MPI backend (batch_distributed.cpp).
#include <atomic>
#include <functional>
#include <vector>

#include "engine/batch.h"

namespace tumbledock::engine::internal {

/// Evaluates i = first .. first + count − 1 on `threads` threads into (*statuses)[i], skipping
/// those not started once *cancel is set (cancel may be null). No observer.
void EvaluateRange(long first, long count, const std::function<void(long index)>& evaluate,
                   int threads, std::atomic<bool>* cancel, std::vector<EvaluationStatus>* statuses);

/// Whether RunBatch spreads this batch over the ranks: an MPI run, a codec, more than one point,
/// and not inside another distributed batch's evaluation. The same answer on every rank (they run
/// the same control flow).
bool SpreadOverRanks(long n, const BatchOptions& options);

/// The MPI backend of RunBatch (batch.h, "Ranks"); requires SpreadOverRanks.
std::vector<EvaluationStatus> DistributedBatch(long n, const std::function<void(long index)>& evaluate,
                                               const BatchOptions& options);

}  // namespace tumbledock::engine::internal
