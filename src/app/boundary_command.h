#pragma once
/// `tumbledock run` for a boundary study (kind boundary): see boundary/boundary_study.h.
#include <string>

#include "app/commands.h"
#include "report/provenance.h"
#include "study/study.h"

namespace tumbledock::app {

/// Runs the boundary study into `dir`: report.json (result.points, result.fit,
/// result.verification) and the figures. Progress on stderr unless options.quiet.
int RunBoundary(const study::Study& study, const std::string& dir, const RunOptions& options,
                report::Provenance provenance);

}  // namespace tumbledock::app
