#pragma once
/// `tumbledock run` for the search studies (kinds worstcase, design, sizing; search/).
/// Outputs in the folder: report.json, evaluations.jsonl (one line per evaluation, appended as
/// it finishes, rewritten in index order at the end — atomically), and the figures:
/// best_so_far.png (search vs random sampling), design_curve.png, sizing.png.
#include <string>

#include "app/commands.h"
#include "report/provenance.h"
#include "study/study.h"

namespace tumbledock::app {

int RunWorstCase(const study::Study& study, const std::string& dir, const RunOptions& options,
                 report::Provenance provenance);
int RunDesign(const study::Study& study, const std::string& dir, const RunOptions& options,
              report::Provenance provenance);
int RunSizing(const study::Study& study, const std::string& dir, const RunOptions& options,
              report::Provenance provenance);

}  // namespace tumbledock::app
