#pragma once
/// A study's job run in memory: one Run overload per kind returns the kind's typed outcome (its
/// evaluations on the engine; journals stream into the folder as they finish), and the kind's
/// writer in report/ turns it into the folder's outputs. RunJob does both for any kind with
/// std::visit; the feasibility kind runs its parts the same way and composes their outcomes.
#include <chrono>
#include <iostream>
#include <string>

#include "analysis/campaign.h"
#include "app/commands.h"
#include "boundary/boundary_study.h"
#include "engine/progress.h"
#include "feasibility/feasibility_outcome.h"
#include "report/boundary_output.h"
#include "report/campaign_output.h"
#include "report/feasibility_output.h"
#include "report/output_target.h"
#include "report/probabilistic_output.h"
#include "report/search_output.h"
#include "report/simulation_output.h"
#include "scenario/simulation_run.h"
#include "search/design.h"
#include "search/sizing.h"
#include "search/worst_case_check.h"
#include "study/study_job.h"

namespace tumbledock::app {

/// How a job runs.
struct RunContext {
  std::string directory;  ///< the study's folder (exists): journals stream into it
  std::string label;      ///< the study's name, in messages
  int threads = 1;        ///< engine threads (≥ 1)
  bool quiet = false;     ///< no messages on stderr
  engine::ProgressObserver progress;  ///< app/progress_printer.h (empty: quiet)
  bool resume = false;    ///< keep the journal's finished cases (campaigns) or answers (restart.jsonl)
  long stop_after = -1;   ///< campaigns, testing aid: stop after this many new cases (−1: all)
  std::string study_text; ///< the resolved study: a journal compares it on resume
};

scenario::SimulationRun Run(const study::SimulationJob& job, const RunContext& context);
analysis::CampaignRun Run(const study::CampaignJob& job, const RunContext& context);
search::CheckedWorstCase Run(const study::WorstCaseJob& job, const RunContext& context);
search::DesignResult Run(const study::DesignJob& job, const RunContext& context);
search::SizingResult Run(const study::SizingJob& job, const RunContext& context);
boundary::BoundaryRun Run(const boundary::BoundaryJob& job, const RunContext& context);
/// Kinds reliability and sensitivity (app/run_probabilistic.cpp).
analysis::ReliabilityResult Run(const study::ReliabilityJob& job, const RunContext& context);
analysis::SensitivityResult Run(const study::SensitivityJob& job, const RunContext& context);
/// Campaign cases a feasibility study hands to its searches as warm starts: the worst few
/// suffice for "search ≥ sampling" (the worst one alone guarantees it); more would spend the
/// search's budget.
inline constexpr std::size_t kCampaignWarmStarts = 3;
/// The parts, each a study of its own kind run into its sub-folder, then the verdict.
feasibility::FeasibilityOutcome Run(const study::FeasibilityJob& job, const RunContext& context);

/// Whether the outcome is whole (a campaign stopped early is not: it writes no report).
inline bool Complete(const analysis::CampaignRun& run) { return run.complete; }
template <class Outcome>
bool Complete(const Outcome&) { return true; }

/// The exit code an outcome gives (app/commands.h): 1 for a sizing whose recommended wheel is not
/// verified (a negative finding: its report is still written), else 0.
inline int ExitCode(const search::SizingResult& z) { return z.verified ? kExitSuccess : kExitFailure; }
template <class Outcome>
int ExitCode(const Outcome&) { return kExitSuccess; }

/// Runs `job` and, when its outcome is complete, writes its outputs; `written` receives
/// report.json's result (null when nothing was written). Gnuplot's complaints are warnings.
template <class Job>
auto RunAndWrite(const Job& job, report::OutputTarget target, const RunContext& context,
                 report::Written* written) {
  auto outcome = Run(job, context);
  *written = report::Written{};
  if (!Complete(outcome)) return outcome;
  target.provenance.end = std::chrono::system_clock::now();
  *written = report::WriteOutputs(target, job, outcome);
  if (!written->warning.empty()) std::cerr << "warning: " << written->warning << "\n";
  return outcome;
}

/// Runs the job of any kind into target.directory and prints its one-line summary; returns the
/// exit code (app/commands.h): 1 for a campaign stopped before its last case and for a sizing
/// whose recommended wheel is not verified (a negative finding, its report still written).
int RunJob(const study::StudyJob& job, const report::OutputTarget& target,
           const RunContext& context);

}  // namespace tumbledock::app
