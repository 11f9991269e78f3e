#pragma once
/// Progress of a long run, for the people watching it. Every analysis reports through this one
/// observer type and only the application renders it (app/progress_printer.h: a terminal gets one
/// updating line, a log gets periodic lines), so no layer below it writes to the console.
/// Observers are called serialised (engine::RunBatch's on_finished, or one thread).
#include <functional>
#include <string>

namespace tumbledock::engine {

struct ProgressEvent {
  std::string unit;    ///< what is counted: "cases", "evaluations", "points", "s" (simulated)
  double done = 0;     ///< finished so far (resumed ones included)
  double total = 0;    ///< planned (0: unknown)
  long not_ok = 0;     ///< of them, not ok (shown when > 0)
  std::string detail;  ///< shown with the count ("worst so far 0.8 N·m·s"), may be ""
  /// A line worth keeping (a point's root, a stage that starts): always shown, never replaced.
  std::string note;
};

/// Empty: nobody is watching (quiet).
using ProgressObserver = std::function<void(const ProgressEvent&)>;

/// Calls `observer` with `event` if there is one.
inline void Report(const ProgressObserver& observer, const ProgressEvent& event) {
  if (observer) observer(event);
}
/// A note alone.
inline void Note(const ProgressObserver& observer, const std::string& note) {
  if (observer) observer(ProgressEvent{"", 0, 0, 0, "", note});
}

}  // namespace tumbledock::engine
