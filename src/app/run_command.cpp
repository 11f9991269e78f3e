#include <stdlib.h>

#include <cerrno>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/commands.h"
#include "app/output_folder.h"
#include "app/progress_printer.h"
#include "app/run_estimate.h"
#include "app/run_job.h"
#include "core/error.h"
#include "core/safe_file.h"
#include "engine/ranks.h"
#include "report/html_report.h"
#include "study/study.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;

/// The default study is looked up in the working directory, then in the source tree this
/// binary was built from (so `build/tumbledock run` works from anywhere in a checkout).
std::string ResolveStudyPath(const std::string& given) {
  if (!given.empty()) return given;
  if (fs::exists(kDefaultStudy)) return kDefaultStudy;
  const fs::path in_source = fs::path(TUMBLEDOCK_SOURCE_DIR) / kDefaultStudy;
  return fs::exists(in_source) ? in_source.string() : std::string(kDefaultStudy);
}

std::string DefaultOutDir(const std::string& study_path, const std::string& name) {
  // Next to the repository's reports/ when the study is one of the repository's.
  const fs::path study_dir = fs::absolute(study_path).parent_path();
  if (study_dir.filename() == "studies") return (study_dir.parent_path() / "reports" / name).string();
  return (fs::path("reports") / name).string();
}

/// The folder a rank above 0 of an MPI run writes into: its own temporary copy of `dir` (resume
/// reads the journal there, as rank 0 does in `dir`), removed when the run ends. Every rank runs
/// the whole study (engine/ranks.h), so no writer needs to know which rank it is on.
class WorkerFolder {
 public:
  WorkerFolder(const std::string& dir, bool copy) {
    std::string pattern = (fs::temp_directory_path() / "tumbledock-rank-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error(FileError("cannot create a temporary folder for rank " +
                                             std::to_string(engine::WorldRanks().rank) + ":",
                                         pattern, errno));
    }
    path_ = pattern;
    if (copy && fs::exists(dir)) {
      // Links are copied as links, so a rank's copy refuses what rank 0 refuses in DIR (a link
      // inside an output folder is never followed) instead of running on without it.
      fs::copy(dir, path_,
               fs::copy_options::recursive | fs::copy_options::overwrite_existing |
                   fs::copy_options::copy_symlinks);
    }
  }
  ~WorkerFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

int ThreadCount(int requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

}  // namespace

/// report.html beside a freshly written report.json (report/html_report.h).
void WriteHumanReport(const std::string& dir, bool quiet) {
  report::WriteHtmlReport(dir);
  if (!quiet) std::cerr << "wrote " << (fs::path(dir) / report::kHtmlReportFile).string() << "\n";
}

int Run(const RunOptions& options) {
  const std::string path = ResolveStudyPath(options.study_path);
  const study::Study s = study::LoadStudy(path);
  if (engine::WorldRanks().Coordinator()) {
    for (const std::string& w : s.warnings) std::cerr << "warning: " << w << "\n";
  }
  const std::string dir = options.out_dir.empty() ? DefaultOutDir(path, s.name) : options.out_dir;
  return RunStudy(s, path, dir, options);
}

int RunStudy(const study::Study& s, const std::string& path, const std::string& given_dir,
             const RunOptions& given) {
  const study::StudyKindInfo& kind = study::InfoOf(s.kind);
  if (given.resume && !kind.resumable) {
    throw ConfigError(path, "/kind",
                      "--resume applies to montecarlo, sweep, worstcase, design, sizing, boundary "
                      "and feasibility studies, not to " + std::string(kind.name));
  }
  // Rank 0 alone writes the folder, so it alone claims it (app/output_folder.h: checked, locked
  // for the run, marked, the previous report removed) before anything runs; the other ranks learn
  // whether it could and stop with it rather than wait for it in a batch.
  std::optional<OutputFolder> folder;
  std::exception_ptr refusal;
  if (engine::WorldRanks().Coordinator()) {
    try {
      folder.emplace(given_dir, given.resume, given.force);
    } catch (...) {
      refusal = std::current_exception();
    }
  }
  if (!engine::CoordinatorSays(refusal == nullptr)) {
    if (refusal) std::rethrow_exception(refusal);
    // Rank 0 says why; an input error is printed there only (cli/main.cpp).
    throw ConfigError(given_dir, "", "rank 0 could not claim the output folder");
  }
  // Rank 0 alone writes the folder and talks to the user; the others work in a private copy.
  RunOptions options = given;
  std::optional<WorkerFolder> worker;
  if (!engine::WorldRanks().Coordinator()) {
    worker.emplace(given_dir, given.resume);
    options.quiet = true;
  }
  const std::string dir = worker ? worker->path() : given_dir;
  // Every copy is taken before rank 0 writes anything: a journal that grew while a rank copied it
  // would give that rank other cases to run than rank 0's.
  engine::SynchroniseRanks();
  RunContext context;
  context.directory = dir;
  context.label = s.name;
  context.threads = kind.threaded ? ThreadCount(options.threads) : 1;
  context.quiet = options.quiet;
  context.progress = options.progress ? options.progress : ProgressPrinter(s.name, options.quiet);
  context.resume = options.resume;
  context.stop_after = options.stop_after;
  context.study_text = s.resolved.dump();
  report::OutputTarget target{dir, study::ToString(s.kind), s.name, s.resolved, {}};
  target.provenance.start = std::chrono::system_clock::now();
  target.provenance.study_file = path;
  target.provenance.seed = s.seed;
  target.provenance.threads = context.threads;
  if (!options.quiet) {
    // Before anything runs, what it may cost: the ceiling from the study's budgets
    // (app/run_estimate.h); the progress line's ETA follows once evaluations finish.
    std::cerr << s.name << ": plan: "
              << Describe(EstimateRun(s), context.threads, engine::WorldRanks().size) << "\n";
  }
  const int code = RunJob(s.Job(), target, context);
  if (code == kExitSuccess) WriteHumanReport(dir, options.quiet);
  return code;
}

int Validate(const std::string& study_path, bool print_resolved) {
  const study::Study s = study::LoadStudy(study_path);
  for (const std::string& w : s.warnings) std::cerr << "warning: " << w << "\n";
  if (print_resolved) {
    std::cout << s.resolved.dump(2) << "\n";
  } else {
    std::cout << study_path << ": valid " << study::ToString(s.kind) << " study \"" << s.name
              << "\"\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::app
