#pragma once
/// `tumbledock run` for a feasibility study (kind feasibility, feasibility/feasibility_settings.h): runs
/// each part (app/feasibility_parts.h) as its own study kind into DIR/<part>/ (a full report
/// there: report.json, report.html, figures), the searches warm-started from the campaign's
/// worst cases over their set; reads every run of every part back into one body of evidence
/// (feasibility/evidence.h, written to DIR/evidence.jsonl) and computes from it the requirement
/// table (feasibility/requirement_table.h), the wheel recommendation and its verification
/// (feasibility/wheel_recommendation.h, wheel_verification.h), each part's quality gate
/// (feasibility/quality.h) and the verdict with its confidence; writes DIR/report.json.
#include <string>

#include "app/commands.h"
#include "app/feasibility_parts.h"
#include "report/provenance.h"
#include "study/study.h"

namespace tumbledock::app {

int RunFeasibility(const study::Study& study, const std::string& dir, const RunOptions& options,
                   report::Provenance provenance);

}  // namespace tumbledock::app
