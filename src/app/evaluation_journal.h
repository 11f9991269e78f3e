#pragma once
/// evaluations.jsonl while a search runs: each evaluation appended (and flushed) as it finishes,
/// so a killed search leaves what it evaluated, and each one counted for the progress observer
/// (with the worst objective so far). The search kind's
/// writer (report/search_output.h) replaces it atomically by the history in index order.
#include <fstream>
#include <string>

#include "engine/progress.h"
#include "search/worst_case.h"

namespace tumbledock::app {

class EvaluationJournal {
 public:
  EvaluationJournal(const std::string& directory, engine::ProgressObserver progress);
  /// Feeds the journal; the optimiser calls it serialised (one evaluation at a time).
  search::Progress Observer();

 private:
  void Add(const search::Evaluation& e);

  engine::ProgressObserver progress_;
  std::ofstream out_;
  long count_ = 0;
  double best_ = 0.0;
};

}  // namespace tumbledock::app
