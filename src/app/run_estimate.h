#pragma once
/// What a run will cost, said before it starts (issue 17): an upper bound on its closed-loop
/// simulations from the study's own budgets, their control steps (each run to its full duration),
/// the time those take at a documented cost per control step, and the size of what it writes.
/// Searches, boundaries and captures usually stop well before their budgets, so the time is a
/// ceiling, not a forecast: the progress line's ETA (app/progress_printer.h) is the forecast once
/// evaluations finish. docs/estimate.md gives every formula and where its constants were measured.
#include <string>

#include "study/study.h"

namespace tumbledock::app {

/// One control step of the closed loop on one core of the reference machine [s], a ceiling: the
/// 600 s nominal docking (6,000 steps at 10 Hz) takes 54–58 ms in bench/docking_bench (issue 19,
/// docs/performance.md), 9–10 µs a step; 15 µs leaves room for the steps that cost more (more
/// warm-start iterations, the exact closed-loop check when the certificate is inconclusive). A
/// run's step count bounds its cost: the SDRE solve dominates every step.
inline constexpr double kSecondsPerControlStep = 15e-6;

/// Bytes each output record takes, measured on the committed reports (docs/estimate.md).
inline constexpr double kTrajectoryRowBytes = 900;     ///< trajectory.csv, one output step
inline constexpr double kCaseRecordBytes = 1'500;      ///< cases.jsonl, one campaign case
inline constexpr double kEvaluationRecordBytes = 1'000;///< evaluations.jsonl, one search evaluation
inline constexpr double kRestartRecordBytes = 1'600;   ///< restart.jsonl, one journalled answer
inline constexpr double kEvidenceRecordBytes = 700;    ///< evidence.jsonl, one feasibility run
inline constexpr double kFiguresBytes = 1.5e6;         ///< figures, report.json and report.html

struct RunEstimate {
  double simulations = 0.0;    ///< at most (the budgets' sum)
  double control_steps = 0.0;  ///< at most: every simulation to its full duration
  double output_bytes = 0.0;   ///< about: the journals at their budgets, plus the figures
  /// A boundary runs: its root searches stop at their tolerance long before the ceiling (the
  /// committed boundaries spent 4–7 % of it), which the description says.
  bool boundary = false;
  /// The ceiling on the run's time on `threads` threads at kSecondsPerControlStep [s].
  double TimeCeiling(int threads) const;
  RunEstimate& operator+=(const RunEstimate& other);
};

/// The estimate of study `s` (any kind; a feasibility study sums its parts).
RunEstimate EstimateRun(const study::Study& s);

/// One line for the console, e.g. "at most 2,310 simulations (1.4e+07 control steps): at most
/// 1.8 min on 2 threads; about 5.2 MB written"; with MPI ranks "... on 4 ranks x 2 threads" (the
/// time then for ranks × threads workers).
std::string Describe(const RunEstimate& e, int threads, int ranks = 1);

}  // namespace tumbledock::app
