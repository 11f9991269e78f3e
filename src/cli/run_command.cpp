#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "report/gnuplot.h"
#include "report/report_writer.h"
#include "report/simulation_output.h"
#include "study/study.h"

namespace tumbledock::cli {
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

int RunSimulation(const study::Study& s, const std::string& dir, const RunOptions& options,
                  report::Provenance provenance) {
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState initial = study::InitialPlantState(s.simulation, plant);
  const sim::ControlLaw law = study::MakeControlLaw(s.simulation, plant);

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

  nlohmann::json result = report::SimulationResultJson(metrics, s.simulation.plant.limits, files);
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

int Run(const RunOptions& options) {
  report::Provenance provenance;
  provenance.start = std::chrono::system_clock::now();
  const std::string path = ResolveStudyPath(options.study_path);
  const study::Study s = study::LoadStudy(path);
  const std::string dir = options.out_dir.empty() ? DefaultOutDir(path, s.name) : options.out_dir;
  fs::create_directories(dir);
  provenance.study_file = path;
  provenance.seed = s.seed;
  provenance.threads = options.threads > 0 ? options.threads : 1;
  switch (s.kind) {
    case study::StudyKind::kSimulation:
      return RunSimulation(s, dir, options, provenance);
  }
  return kExitFailure;
}

int Validate(const std::string& study_path, bool print_resolved) {
  const study::Study s = study::LoadStudy(study_path);
  if (print_resolved) {
    std::cout << s.resolved.dump(2) << "\n";
  } else {
    std::cout << study_path << ": valid " << study::ToString(s.kind) << " study \"" << s.name
              << "\"\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::cli
