// tumbledock: design-space exploration for capturing a tumbling, noncooperative debris object.
#include <CLI/CLI.hpp>
#include <signal.h>
#include <unistd.h>

#include <iostream>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "engine/ranks.h"

namespace {

/// SIGINT / SIGTERM: every journal is written a whole line per write() as each case or
/// evaluation finishes, so stopping at once loses nothing finished; say how to continue (only
/// async-signal-safe calls here) and exit 128 + the signal, as the shell reports it.
extern "C" void StopOnSignal(int signal_number) {
  static const char kMessage[] =
      "\ntumbledock: stopped by a signal; every case or evaluation that finished is in the "
      "output folder's journal: run the same command with --resume to continue\n";
  const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  (void)ignored;
  ::_exit(128 + signal_number);
}

void StopCleanlyOnSignals() {
  struct sigaction action {};
  action.sa_handler = StopOnSignal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

/// --threads N: 0 (all cores) up to kMaxThreads (core/input_limits.h, why that limit). Checked as
/// text before CLI11 converts it, so that 4294967298 is not wrapped into range.
CLI::Validator ThreadCountValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string limit = std::to_string(tumbledock::kMaxThreads);
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || text.size() > limit.size() + 1 || std::stol(text) > tumbledock::kMaxThreads) {
          return "expected a whole number of worker threads in 0.." + limit + " (0: all cores), got " +
                 text + "; more threads than cores gain nothing and the OpenMP runtime fails long "
                 "before 10^5";
        }
        return "";
      },
      "0.." + std::to_string(tumbledock::kMaxThreads));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tumbledock;
  StopCleanlyOnSignals();
  // Under mpirun/srun: every rank runs the same command (engine/ranks.h).
  const engine::RankSession ranks(&argc, &argv);
  CLI::App app{"tumbledock: SDRE docking to a tumbling debris object, worst cases, saturation "
               "boundaries and wheel sizing"};
  app.require_subcommand(1);

  app::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a study and write report.json (and more) "
                                                "into the output folder");
  run_cmd->add_option("study", run.study_path,
                      std::string("Study file (default: ") + app::kDefaultStudy + ")");
  run_cmd->add_option("--out", run.out_dir, "Output folder (default: reports/<study name>)");
  run_cmd->add_option("--threads", run.threads,
                      "Worker threads, 0.." + std::to_string(kMaxThreads) + " (default: all cores)")
      ->check(ThreadCountValidator());
  run_cmd->add_flag("--quiet", run.quiet, "No progress output");
  run_cmd->add_flag("--resume", run.resume,
                    "Continue a stopped run in OUT: a campaign runs only the cases missing from "
                    "cases.jsonl; a search, design, sizing, boundary or feasibility study replays "
                    "the evaluations in restart.jsonl instead of simulating them (refused when the "
                    "study changed)");
  run_cmd->add_flag("--force", run.force,
                    "Write into OUT even when it is not empty and not a tumbledock output folder "
                    "(nothing in it is deleted; files with tumbledock's names are replaced)");
  run_cmd->add_option("--stop-after", run.stop_after,
                      "Campaigns, for tests: stop after this many new cases")
      ->check(CLI::NonNegativeNumber);

  app::RerunOptions rerun;
  CLI::App* rerun_cmd = app.add_subcommand(
      "rerun", "Reproduce one case of a campaign with its trajectory and figures");
  rerun_cmd->add_option("dir", rerun.campaign_dir, "The campaign's output folder")->required();
  rerun_cmd->add_option("--case", rerun.case_index, "Case index")->required()
      ->check(CLI::NonNegativeNumber);
  rerun_cmd->add_option("--out", rerun.out_dir, "Output folder (default: DIR/case-I)");
  rerun_cmd->add_flag("--quiet", rerun.quiet, "No progress output");
  rerun_cmd->add_flag("--force", rerun.force,
                      "Write into OUT even when it is not empty and not a tumbledock output folder");

  std::string validate_path;
  bool print_resolved = false;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Check a study without running it");
  validate_cmd->add_option("study", validate_path, "Study file")->required();
  validate_cmd->add_flag("--print", print_resolved, "Print the study with every default filled in");

  std::string report_dir;
  bool report_quiet = false;
  CLI::App* report_cmd = app.add_subcommand(
      "report", "Regenerate DIR/report.html from DIR/report.json without re-running");
  report_cmd->add_option("dir", report_dir, "A run's output folder (holds report.json)")->required();
  report_cmd->add_flag("--quiet", report_quiet, "No progress output");

  app::ExportOptions export_options;
  CLI::App* export_cmd = app.add_subcommand(
      "export", "Write a run's cases (campaigns) or evaluations (searches) as one columnar HDF5 "
                "or CSV table, parameters and metrics with their units");
  export_cmd->add_option("dir", export_options.directory,
                         "A run's output folder (holds cases.jsonl or evaluations.jsonl)")
      ->required();
  // Checked by the app (tabular/table_export.h), so a wrong format is exit 2 with its message.
  export_cmd->add_option("--format", export_options.format, "hdf5 (default) or csv");
  export_cmd->add_option("--out", export_options.out,
                         "The file to write (default: DIR/cases.h5, DIR/evaluations.csv, ...)");
  export_cmd->add_flag("--quiet", export_options.quiet, "No message");

  // Every rank reads the same command line and study, so a usage or input error is the same on
  // each: rank 0 alone says it. Another error may be one rank's own (its node, its folder).
  const bool coordinator = engine::WorldRanks().Coordinator();
  const std::string who =
      coordinator ? std::string() : "rank " + std::to_string(engine::WorldRanks().rank) + ": ";
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11's own exit codes (105, 106, ...) become ours: 0 for --help, 2 for bad usage.
    if (coordinator) app.exit(e);
    return e.get_exit_code() == 0 ? app::kExitSuccess : app::kExitInvalidInput;
  }

  try {
    if (*run_cmd) return app::Run(run);
    if (*rerun_cmd) return app::Rerun(rerun);
    if (*validate_cmd) return app::Validate(validate_path, print_resolved);
    if (*report_cmd) return app::Report(report_dir, report_quiet);
    if (*export_cmd) return app::Export(export_options);
  } catch (const ConfigError& e) {
    if (coordinator) std::cerr << "error: invalid input\n" << e.what() << "\n";
    return app::kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << who << "error: " << e.what() << "\n";
    // The other ranks may wait for this one in a batch: end them all.
    if (engine::WorldRanks().Distributed()) engine::AbortRun(app::kExitFailure);
    return app::kExitFailure;
  }
  return app::kExitFailure;
}
