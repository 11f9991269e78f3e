#pragma once
/// `tumbledock run` for a feasibility study (kind feasibility, study/feasibility_spec.h): runs
/// each part as its own study kind into DIR/<part>/ (a full report there: report.json,
/// report.html, figures), gathers the demands of every case into the requirement table
/// (feasibility/requirements.h) and writes DIR/report.json with the verdict.
#include <string>

#include "cli/commands.h"
#include "report/provenance.h"
#include "study/study.h"

namespace tumbledock::cli {

int RunFeasibility(const study::Study& study, const std::string& dir, const RunOptions& options,
                   report::Provenance provenance);

/// The study a part runs: the feasibility study's resolved sections with kind `kind`, the
/// sections that kind does not read removed and, with `lift_limits`, the actuator limits
/// lifted (so the part measures demands). Exposed for tests.
nlohmann::json PartStudyJson(const study::Study& study, const std::string& part,
                             const std::string& kind, bool lift_limits);

}  // namespace tumbledock::cli
