#pragma once
/// Where a study's outputs go and what every report.json carries besides its result: the
/// folder, the kind, the study (resolved) and the provenance. Each kind's writer (one per kind:
/// simulation_output.h, campaign_output.h, search_output.h, boundary_output.h,
/// feasibility_output.h, probabilistic_output.h) takes one of these and its kind's typed outcome and returns Written.
#include <nlohmann/json.hpp>
#include <string>

#include "report/provenance.h"

namespace tumbledock::report {

struct OutputTarget {
  std::string directory;          ///< exists; every file goes inside it
  std::string kind;               ///< report.json /kind
  std::string title;              ///< the study's name: figure titles
  nlohmann::json resolved_study;  ///< report.json /study
  Provenance provenance;          ///< report.json /provenance (end time set by the caller)
};

/// What a writer wrote: report.json's `result` and gnuplot's complaint ("" when none), which is
/// a warning, never a failure (report/gnuplot.h).
struct Written {
  nlohmann::json result;
  std::string warning;
};

/// DIR/report.json from the target and `result` (report/report_writer.h).
void WriteReport(const OutputTarget& target, const nlohmann::json& result);

}  // namespace tumbledock::report
