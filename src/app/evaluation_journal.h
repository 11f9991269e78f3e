#pragma once
/// evaluations.jsonl while a search runs: each evaluation appended (and flushed) as it finishes,
/// so a killed search leaves what it evaluated, and each one counted for the progress observer
/// (with the worst objective so far). The search kind's
/// writer (report/search_output.h) replaces it atomically by the history in index order.
///
/// The journal is started afresh as a new file renamed onto DIR/evaluations.jsonl (core/
/// safe_file.h), so a symbolic link planted there is replaced, never truncated through.
#include <string>

#include "core/safe_file.h"

#include "engine/progress.h"
#include "search/worst_case.h"

namespace tumbledock::app {

class EvaluationJournal {
 public:
  EvaluationJournal(const std::string& directory, engine::ProgressObserver progress);
  /// Feeds the journal; the optimiser calls it serialised (one evaluation at a time).
  search::Progress Observer();
  /// A write that failed is remembered (the optimiser must not see an exception: NLopt would
  /// report it as a bare "nlopt failure"); the caller throws it once the search returns.
  void ThrowIfFailed() const;

 private:
  void Add(const search::Evaluation& e);

  engine::ProgressObserver progress_;
  TemporaryFile file_;
  std::string error_;  ///< the first failed write's message ("" while none failed)
  long count_ = 0;
  double best_ = 0.0;
};

}  // namespace tumbledock::app
