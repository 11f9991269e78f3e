#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/commands.h"
#include "app/boundary_command.h"
#include "app/feasibility_command.h"
#include "app/search_commands.h"
#include "analysis/campaign.h"
#include "analysis/statistics.h"
#include "core/error.h"
#include "report/campaign_output.h"
#include "report/gnuplot.h"
#include "report/html_report.h"
#include "report/report_writer.h"
#include "report/simulation_output.h"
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

/// Runs the study's simulation with its trajectory and figures. `extra` is merged into the
/// result (rerun: the campaign case); `metrics_out` receives the run's metrics.
int RunSimulation(const study::Study& s, const std::string& dir, const RunOptions& options,
                  report::Provenance provenance, const nlohmann::json& extra = nullptr,
                  sim::RunMetrics* metrics_out = nullptr) {
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState initial = scenario::InitialPlantState(s.simulation, plant);
  const sim::ControlLaw law = scenario::MakeControlLaw(s.simulation, plant);

  std::vector<sim::TrajectorySample> samples;
  const double duration = s.simulation.settings.duration;
  double next_progress = 0.0;
  const bool interactive = ::isatty(STDERR_FILENO) != 0;
  const sim::TrajectoryObserver observer = [&](const sim::TrajectorySample& sample) {
    samples.push_back(sample);
    if (!options.quiet && sample.t >= next_progress) {
      // A terminal gets one updating line; a log gets a line per 2% of the run.
      std::cerr << (interactive ? "\r" : "") << s.name << ": t = " << static_cast<int>(sample.t) << " / "
                << static_cast<int>(duration) << " s, grip distance "
                << sample.points.r_pts_O.norm() << " m" << (interactive ? "        " : "\n")
                << std::flush;
      next_progress = sample.t + duration / 50.0;
    }
  };
  const sim::RunMetrics metrics = sim::Simulate(plant, initial, law, s.simulation.settings, observer);
  if (!options.quiet && interactive) std::cerr << "\n";

  report::WriteTrajectoryCsv((fs::path(dir) / "trajectory.csv").string(), samples);
  nlohmann::json files{{"trajectory", "trajectory.csv"}};
  std::string warning;
  const std::vector<std::string> figures =
      report::PlotSimulation(dir, s.name, s.simulation.plant.limits.wheel_momentum, &warning);
  for (const std::string& f : figures) files[fs::path(f).stem().string()] = f;
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";

  if (metrics_out != nullptr) *metrics_out = metrics;
  nlohmann::json result = report::SimulationResultJson(metrics, s.simulation.plant.limits, files);
  if (extra.is_object()) result.update(extra);
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, "simulation", s.resolved, provenance, result);
  if (!options.quiet) {
    std::cerr << s.name << ": " << sim::ToString(metrics.status)
              << (metrics.captured ? ", captured at t = " + std::to_string(metrics.capture_time) + " s"
                                   : std::string(""))
              << ", peak wheel momentum " << metrics.peak_wheel_momentum << " N·m·s"
              << (metrics.saturated ? " (saturated)" : "") << "\n"
              << "wrote " << (fs::path(dir) / "report.json").string() << "\n";
  }
  return kExitSuccess;
}

}  // namespace

/// report.html beside a freshly written report.json (report/html_report.h).
void WriteHumanReport(const std::string& dir, bool quiet) {
  report::WriteHtmlReport(dir);
  if (!quiet) std::cerr << "wrote " << (fs::path(dir) / report::kHtmlReportFile).string() << "\n";
}

namespace {

int ThreadCount(int requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

int RunCampaignStudy(const study::Study& s, const std::string& dir, const RunOptions& options,
                     report::Provenance provenance) {
  const analysis::CaseSampler sampler(s.campaign);
  analysis::CampaignOptions o;
  o.directory = dir;
  o.threads = provenance.threads;
  o.resume = options.resume;
  o.study_text = s.resolved.dump();
  o.quiet = options.quiet;
  o.label = s.name;
  o.stop_after = options.stop_after;
  const analysis::CampaignRun run = analysis::RunCampaign(sampler, study::MakeCaseFunction(s), o);
  if (!run.complete) {
    std::cerr << s.name << ": stopped with " << run.records.size() << " of " << s.campaign.cases
              << " cases in " << (fs::path(dir) / analysis::kJournalFile).string()
              << "; continue with --resume\n";
    return kExitFailure;
  }
  nlohmann::json files{{"cases", analysis::kJournalFile},
                       {"study_copy", analysis::kStudyCopyFile},
                       {"plot_data", "campaign_cases.dat"}};
  std::string warning;
  for (const std::string& f : report::PlotCampaign(dir, s.name, s.campaign, run.records, &warning)) {
    files[fs::path(f).stem().string()] = f;
  }
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  const nlohmann::json result = report::CampaignResultJson(s.campaign, run, files);
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, study::ToString(s.kind), s.resolved, provenance, result);
  if (!options.quiet) {
    const nlohmann::json& f = result["summary"]["feasible_fraction"];
    const nlohmann::json& q = result["summary"]["peak_wheel_momentum"]["quantiles"];
    std::cerr << s.name << ": " << run.records.size() << " cases (" << run.resumed
              << " resumed, " << run.ran << " run in " << run.wall_time << " s), feasible "
              << f["estimate"].get<double>() << " [" << f["lower_95"].get<double>() << ", "
              << f["upper_95"].get<double>() << "]";
    if (q.contains("p50")) {
      std::cerr << ", peak wheel momentum median " << q["p50"].get<double>() << " max "
                << q["p100"].get<double>() << " N·m·s";
    }
    std::cerr << "\nwrote " << (fs::path(dir) / "report.json").string() << "\n";
  }
  return kExitSuccess;
}

}  // namespace

int Rerun(const RerunOptions& options) {
  report::Provenance provenance;
  provenance.start = std::chrono::system_clock::now();
  const std::string study_path = (fs::path(options.campaign_dir) / analysis::kStudyCopyFile).string();
  if (!fs::exists(study_path)) {
    throw ConfigError(options.campaign_dir, "",
                      "not a campaign folder: " + study_path + " does not exist");
  }
  const study::Study campaign = study::LoadStudy(study_path);
  if (!campaign.IsCampaign()) {
    throw ConfigError(study_path, "/kind", "rerun needs a montecarlo or sweep study");
  }
  if (options.case_index < 0 || options.case_index >= campaign.campaign.cases) {
    throw ConfigError(study_path, "/campaign/cases",
                      "case " + std::to_string(options.case_index) + " does not exist: the "
                      "campaign has cases 0.." + std::to_string(campaign.campaign.cases - 1));
  }
  const analysis::CaseSampler sampler(campaign.campaign);
  const scenario::CaseParameters parameters = sampler.Case(options.case_index);
  study::Study single = campaign;
  single.name = campaign.name + "-case-" + std::to_string(options.case_index);
  single.simulation = scenario::ApplyCaseParameters(campaign.simulation, parameters,
                                                 campaign.assumed_misalignment_follows_true);

  // The stored record of this case, if the campaign got that far.
  nlohmann::json stored = nullptr;
  std::string stored_line;
  {
    std::ifstream in(fs::path(options.campaign_dir) / analysis::kJournalFile);
    std::string line;
    while (std::getline(in, line)) {
      const std::optional<analysis::CaseRecord> r = analysis::ParseRecord(line);
      if (r && r->index == options.case_index) {
        stored_line = line;
        stored = nlohmann::json::parse(line);
        break;
      }
    }
  }
  const std::string dir = options.out_dir.empty()
                              ? (fs::path(options.campaign_dir) /
                                 ("case-" + std::to_string(options.case_index))).string()
                              : options.out_dir;
  fs::create_directories(dir);
  provenance.study_file = study_path;
  provenance.seed = campaign.seed;
  provenance.threads = 1;

  // Run once to learn the metrics, then write the report with the comparison.
  RunOptions run_options;
  run_options.quiet = options.quiet;
  sim::RunMetrics metrics;
  scenario::CaseOutcome outcome;
  // The record the rerun would have written, for a byte comparison with the stored one.
  int code = RunSimulation(single, dir, run_options, provenance, nullptr, &metrics);
  outcome.metrics = metrics;
  outcome.wheel_momentum_limit = single.simulation.plant.limits.wheel_momentum;
  const analysis::CaseRecord record = analysis::MakeRecord(parameters, outcome);
  const nlohmann::json record_json = nlohmann::json::parse(record.line);
  nlohmann::json campaign_case{{"source", options.campaign_dir},
                               {"index", options.case_index},
                               {"parameters", record_json["parameters"]},
                               {"record", stored.is_object() ? stored : record_json}};
  if (stored.is_object()) campaign_case["matches_record"] = stored_line == record.line;
  // Rewrite report.json with the campaign case (the figures and trajectory are already there).
  const std::string report_path = (fs::path(dir) / "report.json").string();
  std::ifstream report_in(report_path);
  nlohmann::json report_json = nlohmann::json::parse(report_in);
  report_in.close();
  nlohmann::json result = report_json["result"];
  result["campaign_case"] = campaign_case;
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, "simulation", campaign.resolved, provenance, result);
  if (!options.quiet) {
    std::cerr << single.name << ": "
              << (stored.is_object() ? (stored_line == record.line ? "matches its record"
                                                                    : "DIFFERS from its record")
                                     : "no stored record to compare with")
              << "\n";
  }
  WriteHumanReport(dir, options.quiet);
  if (stored.is_object() && stored_line != record.line) return kExitFailure;
  return code;
}

int Run(const RunOptions& options) {
  const std::string path = ResolveStudyPath(options.study_path);
  const study::Study s = study::LoadStudy(path);
  for (const std::string& w : s.warnings) std::cerr << "warning: " << w << "\n";
  const std::string dir = options.out_dir.empty() ? DefaultOutDir(path, s.name) : options.out_dir;
  return RunStudy(s, path, dir, options);
}

int RunStudy(const study::Study& s, const std::string& path, const std::string& dir,
             const RunOptions& options) {
  report::Provenance provenance;
  provenance.start = std::chrono::system_clock::now();
  fs::create_directories(dir);
  provenance.study_file = path;
  provenance.seed = s.seed;
  provenance.threads = s.IsCampaign() || s.IsSearch() || s.kind == study::StudyKind::kBoundary
                           ? ThreadCount(options.threads)
                           : 1;
  if (options.resume && (!s.IsCampaign() || s.kind == study::StudyKind::kFeasibility)) {
    throw ConfigError(path, "/kind", "--resume applies to montecarlo and sweep studies only");
  }
  int code = kExitFailure;
  switch (s.kind) {
    case study::StudyKind::kSimulation:
      code = RunSimulation(s, dir, options, provenance);
      break;
    case study::StudyKind::kMonteCarlo:
    case study::StudyKind::kSweep:
      code = RunCampaignStudy(s, dir, options, provenance);
      break;
    case study::StudyKind::kBoundary:
      code = RunBoundary(s, dir, options, provenance);
      break;
    case study::StudyKind::kFeasibility:
      code = RunFeasibility(s, dir, options, provenance);
      break;
    case study::StudyKind::kWorstCase:
      code = RunWorstCase(s, dir, options, provenance);
      break;
    case study::StudyKind::kDesign:
      code = RunDesign(s, dir, options, provenance);
      break;
    case study::StudyKind::kSizing:
      code = RunSizing(s, dir, options, provenance);
      break;
  }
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
