#include "app/boundary_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "boundary/boundary_study.h"
#include "report/boundary_output.h"
#include "report/report_writer.h"

namespace tumbledock::app {

int RunBoundary(const study::Study& s, const std::string& dir, const RunOptions& options,
                report::Provenance provenance) {
  namespace fs = std::filesystem;
  boundary::BoundaryOptions o;
  o.threads = provenance.threads;
  o.quiet = options.quiet;
  if (!options.quiet) {
    std::cerr << s.name << ": " << s.boundary.points << " boundary points on " << o.threads
              << " thread(s), then the fit and " << 2 * s.boundary.verification.points
              << " verification runs\n";
  }
  const boundary::BoundaryJob job = s.BoundaryJob();
  const boundary::BoundaryRun run = boundary::RunBoundaryStudy(job, o);
  nlohmann::json files{{"points_data", "boundary_points.dat"}, {"plot_script", "boundary_plots.gp"}};
  std::string warning;
  for (const std::string& f : report::PlotBoundary(dir, job, run, &warning)) {
    files[fs::path(f).stem().string()] = f;
  }
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  const nlohmann::json result = report::BoundaryResultJson(job, run, files);
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, "boundary", s.resolved, provenance, result);
  if (!options.quiet) {
    const nlohmann::json& fit = result["fit"];
    std::cerr << s.name << ": " << run.simulations << " simulations in " << run.wall_time << " s";
    if (fit["status"] == "fitted") {
      std::cerr << "; fit rms " << fit["rms_residual"].get<double>() << " deg/s, max "
                << fit["max_residual"] << ", cv_rms " << fit["cv_rms"];
    }
    std::cerr << "; verification " << result["verification"]["correct_fraction"] << "\nwrote "
              << (fs::path(dir) / "report.json").string() << "\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::app
