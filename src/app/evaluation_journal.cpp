#include "app/evaluation_journal.h"

#include <filesystem>
#include <iostream>

#include "report/search_output.h"

namespace tumbledock::app {

EvaluationJournal::EvaluationJournal(const std::string& directory, const std::string& label,
                                     bool quiet)
    : label_(label), quiet_(quiet),
      out_((std::filesystem::path(directory) / report::kEvaluationsFile).string(), std::ios::trunc),
      t0_(std::chrono::steady_clock::now()) {}

search::Progress EvaluationJournal::Observer() {
  return [this](const search::Evaluation& e) { Add(e); };
}

void EvaluationJournal::Add(const search::Evaluation& e) {
  out_ << e.ToJson().dump() << "\n" << std::flush;
  ++count_;
  if (e.phase != search::Phase::kRandom && (count_ == 1 || e.value > best_)) best_ = e.value;
  const double t = Seconds();
  if (!quiet_ && t >= next_progress_) {
    std::cerr << label_ << ": " << count_ << " evaluations in " << static_cast<int>(t) << " s ("
              << search::ToString(e.phase) << "), worst so far " << best_ << " N·m·s\n";
    next_progress_ = t + 10.0;
  }
}

double EvaluationJournal::Seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

}  // namespace tumbledock::app
