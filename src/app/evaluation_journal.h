#pragma once
/// evaluations.jsonl while a search runs: each evaluation appended (and flushed) as it finishes,
/// so a killed search leaves what it evaluated; with a progress line every 10 s. The search kind's
/// writer (report/search_output.h) replaces it atomically by the history in index order.
#include <chrono>
#include <fstream>
#include <string>

#include "search/worst_case.h"

namespace tumbledock::app {

class EvaluationJournal {
 public:
  EvaluationJournal(const std::string& directory, const std::string& label, bool quiet);
  /// Feeds the journal; the optimiser calls it serialised (one evaluation at a time).
  search::Progress Observer();

 private:
  void Add(const search::Evaluation& e);
  double Seconds() const;

  std::string label_;
  bool quiet_;
  std::ofstream out_;
  std::chrono::steady_clock::time_point t0_;
  long count_ = 0;
  double best_ = 0.0;
  double next_progress_ = 0.0;
};

}  // namespace tumbledock::app
