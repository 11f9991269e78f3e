// Kind boundary's writer (report/boundary_output.h): the figures, then report.json.
#include <filesystem>

#include "report/boundary_output.h"

namespace tumbledock::report {

Written WriteOutputs(const OutputTarget& target, const boundary::BoundaryJob& job,
                     const boundary::BoundaryRun& outcome) {
  nlohmann::json files{{"points_data", "boundary_points.dat"},
                       {"plot_script", "boundary_plots.gp"}};
  Written out;
  for (const std::string& f : PlotBoundary(target.directory, job, outcome, &out.warning)) {
    files[std::filesystem::path(f).stem().string()] = f;
  }
  out.result = BoundaryResultJson(job, outcome, files);
  WriteReport(target, out.result);
  return out;
}

}  // namespace tumbledock::report
