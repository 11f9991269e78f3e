#include "app/kind_runners.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "analysis/campaign.h"
#include "app/boundary_command.h"
#include "app/feasibility_command.h"
#include "app/search_commands.h"
#include "report/campaign_output.h"
#include "report/gnuplot.h"
#include "report/report_writer.h"
#include "report/simulation_output.h"
#include "scenario/case_parameters.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;

int RunSimulationStudy(const study::Study& s, const std::string& dir, const RunOptions& options,
                       report::Provenance provenance) {
  return RunSimulation(s, dir, options, provenance);
}

}  // namespace

const std::vector<KindRunnerRow>& KindRunners() {
  using study::StudyKind;
  static const std::vector<KindRunnerRow> runners = {
      {StudyKind::kSimulation, RunSimulationStudy},  {StudyKind::kMonteCarlo, RunCampaignStudy},
      {StudyKind::kSweep, RunCampaignStudy},         {StudyKind::kFeasibility, RunFeasibility},
      {StudyKind::kWorstCase, RunWorstCase},         {StudyKind::kDesign, RunDesign},
      {StudyKind::kSizing, RunSizing},               {StudyKind::kBoundary, RunBoundary},
  };
  return runners;
}

int RunSimulation(const study::Study& s, const std::string& dir, const RunOptions& options,
                  report::Provenance provenance, const nlohmann::json& extra,
                  sim::RunMetrics* metrics_out) {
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
  const analysis::CampaignRun run = analysis::RunCampaign(sampler, [&s](const scenario::CaseParameters& parameters) {
        return scenario::RunCaseAt(s.simulation, parameters, s.assumed_misalignment_follows_true);
      }, o);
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

}  // namespace tumbledock::app
