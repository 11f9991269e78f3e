#pragma once
/// The subcommands of the `tumbledock` executable. Each returns its exit code:
/// 0 success, 2 invalid input (ConfigError), 1 anything else.
#include <string>

#include "engine/progress.h"
#include "study/study.h"

namespace tumbledock::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInvalidInput = 2;

/// The study `tumbledock run` runs when none is given (the README's main job).
inline constexpr const char kDefaultStudy[] = "studies/feasibility-paper-debris.json";

struct RunOptions {
  std::string study_path;
  std::string out_dir;  ///< "" → reports/<study name>
  int threads = 0;      ///< 0 → all cores
  bool quiet = false;
  bool resume = false;  ///< campaigns: run only the cases missing from DIR/cases.jsonl
  bool force = false;   ///< write into a non-empty folder that is not a tumbledock output
  long stop_after = -1; ///< campaigns, testing aid: stop after this many new cases (−1: all)
  /// Replaces the terminal's progress printer when set (the Python module's callback).
  engine::ProgressObserver progress;
};

struct RerunOptions {
  std::string campaign_dir;  ///< a campaign's output folder (holds campaign_study.json)
  long case_index = -1;
  std::string out_dir;       ///< "" → DIR/case-<I>
  bool quiet = false;
  bool force = false;        ///< write into a non-empty folder that is not a tumbledock output
};

/// Runs a study and writes its outputs (report.json, trajectory.csv or cases.jsonl, figures)
/// into the folder, claimed first (app/output_folder.h: exit 2 for a folder it cannot use). A campaign that stops before its last case (--stop-after) returns 1.
int Run(const RunOptions& options);

/// Runs an already loaded study (read from `study_path`) into `dir`, then writes report.html:
/// the body of Run, also used by a feasibility study for each of its parts.
int RunStudy(const study::Study& s, const std::string& study_path, const std::string& dir,
             const RunOptions& options);

/// Reproduces one case of a finished (or interrupted) campaign as a simulation with its full
/// trajectory and figures; reports whether its metrics equal the stored record.
int Rerun(const RerunOptions& options);

/// Loads and checks a study without running it; prints its resolved form with --print.
int Validate(const std::string& study_path, bool print_resolved);

/// Regenerates DIR/report.html from DIR/report.json (src/report/html_report.h); exit 2 when the
/// folder has no report.json or an invalid one.
int Report(const std::string& directory, bool quiet);

struct ExportOptions {
  std::string directory;      ///< a run's output folder (holds cases.jsonl or evaluations.jsonl)
  std::string format = "hdf5";  ///< "hdf5" or "csv" (tabular/table_export.h)
  std::string out;            ///< "" → DIR/cases.h5 (or evaluations.csv, ...)
  bool quiet = false;
};

/// Writes the folder's table of cases or evaluations as one HDF5 or CSV file
/// (tabular/table_export.h); exit 2 for a folder without one or an unknown format.
int Export(const ExportOptions& options);

/// Writes DIR/report.html from the report.json a run just wrote (every run does).
void WriteHumanReport(const std::string& dir, bool quiet);

}  // namespace tumbledock::app
