#include "app/evaluation_journal.h"

#include <filesystem>
#include <sstream>

#include "report/search_output.h"

namespace tumbledock::app {

EvaluationJournal::EvaluationJournal(const std::string& directory,
                                     engine::ProgressObserver progress)
    : progress_(std::move(progress)),
      out_((std::filesystem::path(directory) / report::kEvaluationsFile).string(),
           std::ios::trunc) {}

search::Progress EvaluationJournal::Observer() {
  return [this](const search::Evaluation& e) { Add(e); };
}

void EvaluationJournal::Add(const search::Evaluation& e) {
  out_ << e.ToJson().dump() << "\n" << std::flush;
  ++count_;
  if (e.phase != search::Phase::kRandom && (count_ == 1 || e.value > best_)) best_ = e.value;
  if (progress_) {
    std::ostringstream detail;
    detail << search::ToString(e.phase) << ", worst so far " << best_ << " N·m·s";
    progress_(engine::ProgressEvent{"evaluations", static_cast<double>(count_), 0, 0,
                                    detail.str(), ""});
  }
}

}  // namespace tumbledock::app
