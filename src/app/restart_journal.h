#pragma once
/// restart.jsonl: the answers a search, design, sizing or boundary run has had, appended as they
/// come (one write() per answer: a kill −9 loses nothing the process had written), so `--resume`
/// replays them instead of simulating again (search/evaluation_cache.h). Its first line is the
/// resolved study; a resume under another study is refused (exit 2), as a campaign's is.
#include <string>

#include "search/evaluation_cache.h"

namespace tumbledock::app {

inline constexpr const char kRestartFile[] = "restart.jsonl";

class RestartJournal {
 public:
  /// A fresh journal in `directory` for `study_text`, or with `resume` the one there: its answers
  /// loaded (a torn last line dropped), the file rewritten without it, appends after. Throws
  /// ConfigError when there is nothing to resume or the study differs.
  RestartJournal(const std::string& directory, const std::string& study_text, bool resume);
  ~RestartJournal();
  RestartJournal(const RestartJournal&) = delete;
  RestartJournal& operator=(const RestartJournal&) = delete;

  search::EvaluationCache& cache() { return cache_; }
  long Loaded() const { return loaded_; }     ///< answers read back on resume
  long Dropped() const { return dropped_; }   ///< lines that were not answers (a torn tail)

 private:
  void Append(const std::string& line);

  std::string path_;
  int fd_ = -1;
  search::EvaluationCache cache_;
  long loaded_ = 0;
  long dropped_ = 0;
};

/// Whether `directory` holds a restart journal (a run there can be resumed).
bool HasRestartJournal(const std::string& directory);

}  // namespace tumbledock::app
