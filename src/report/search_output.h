#pragma once
/// Outputs of the search kinds (worstcase, design, sizing): report.json's result,
/// evaluations.jsonl (every evaluation of the run in index order, written atomically over the
/// journal the run streamed) and the figures: best_so_far.png (search against random sampling),
/// design_curve.png, sizing.png.
#include <nlohmann/json.hpp>
#include <vector>

#include "report/output_target.h"
#include "search/design.h"
#include "search/sizing.h"
#include "search/worst_case_check.h"
#include "study/study_job.h"

namespace tumbledock::report {

inline constexpr const char kEvaluationsFile[] = "evaluations.jsonl";

/// Every evaluation of a worst-case study as evaluations.jsonl lines: the search's history, its
/// random-sampling comparison, then the independent check's (phase "check_…", indices going on),
/// so that whoever reads the evidence (feasibility) sees all of it.
std::vector<nlohmann::json> EvaluationLines(const search::CheckedWorstCase& outcome);
/// The sizing search's history and its random-sampling comparison.
std::vector<nlohmann::json> EvaluationLines(const search::SizingResult& outcome);

Written WriteOutputs(const OutputTarget& target, const study::WorstCaseJob& job,
                     const search::CheckedWorstCase& outcome);
Written WriteOutputs(const OutputTarget& target, const study::DesignJob& job,
                     const search::DesignResult& outcome);
Written WriteOutputs(const OutputTarget& target, const study::SizingJob& job,
                     const search::SizingResult& outcome);

}  // namespace tumbledock::report
