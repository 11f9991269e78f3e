#pragma once
/// The subcommands of the `tumbledock` executable. Each returns its exit code:
/// 0 success, 2 invalid input (ConfigError), 1 anything else.
#include <string>

namespace tumbledock::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInvalidInput = 2;

/// The study `tumbledock run` runs when none is given (the README's main job).
inline constexpr const char kDefaultStudy[] = "studies/paper-nominal.json";

struct RunOptions {
  std::string study_path;
  std::string out_dir;  ///< "" → reports/<study name>
  int threads = 0;      ///< 0 → all cores
  bool quiet = false;
};

/// Runs a study and writes its outputs (report.json, trajectory.csv, figures) into the folder.
int Run(const RunOptions& options);

/// Loads and checks a study without running it; prints its resolved form with --print.
int Validate(const std::string& study_path, bool print_resolved);

}  // namespace tumbledock::cli
