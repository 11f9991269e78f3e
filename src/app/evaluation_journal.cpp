#include "app/evaluation_journal.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "report/search_output.h"

namespace tumbledock::app {

EvaluationJournal::EvaluationJournal(const std::string& directory,
                                     engine::ProgressObserver progress)
    : progress_(std::move(progress)),
      file_((std::filesystem::path(directory) / report::kEvaluationsFile).string()) {
  file_.Commit(/*keep_open=*/true);  // the empty journal in place; appended to below
}

search::Progress EvaluationJournal::Observer() {
  return [this](const search::Evaluation& e) { Add(e); };
}

void EvaluationJournal::ThrowIfFailed() const {
  if (!error_.empty()) throw std::runtime_error(error_);
}

void EvaluationJournal::Add(const search::Evaluation& e) {
  if (error_.empty()) {
    try {
      file_.Write(e.ToJson().dump() + "\n");
    } catch (const std::exception& failure) {
      error_ = failure.what();
    }
  }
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
