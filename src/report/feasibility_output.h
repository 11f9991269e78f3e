#pragma once
/// The feasibility study's outputs: report.json (verdict, requirement table, wheel
/// recommendation, each part with its quality and key numbers) and evidence.jsonl, the one body
/// of evidence (one line per run). Each part's own outputs are in its folder, written by its
/// kind's writer when it ran.
#include <nlohmann/json.hpp>
#include <string>

#include "feasibility/feasibility_outcome.h"
#include "report/output_target.h"
#include "study/study_job.h"

namespace tumbledock::report {

inline constexpr const char kEvidenceFile[] = "evidence.jsonl";

/// Key numbers of a part's result (as its writer wrote it) for the composite report.
nlohmann::json PartSummary(const std::string& kind, const nlohmann::json& result);

Written WriteOutputs(const OutputTarget& target, const study::FeasibilityJob& job,
                     const feasibility::FeasibilityOutcome& outcome);

}  // namespace tumbledock::report
