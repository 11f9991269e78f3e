#pragma once
/// How the application runs each study kind: one runner per kind, each writing its outputs into
/// the folder through report/. RunStudy (app/commands.h) dispatches through KindRunners(), one
/// row per kind of study/study_kinds.h.
#include <string>

#include "app/commands.h"
#include "report/provenance.h"
#include "study/study.h"

namespace tumbledock::app {

/// Runs `study` into `dir`; returns the exit code (app/commands.h).
using KindRunner = int (*)(const study::Study& study, const std::string& dir,
                           const RunOptions& options, report::Provenance provenance);

struct KindRunnerRow {
  study::StudyKind kind;
  KindRunner run;
};

/// One row per study kind.
const std::vector<KindRunnerRow>& KindRunners();

/// kind simulation: the run with its trajectory and figures. `extra` is merged into the result
/// (rerun: the campaign case); `metrics_out` receives the run's metrics.
int RunSimulation(const study::Study& study, const std::string& dir, const RunOptions& options,
                  report::Provenance provenance, const nlohmann::json& extra = nullptr,
                  sim::RunMetrics* metrics_out = nullptr);
/// kinds montecarlo and sweep: the campaign (journal, resume) with its statistics and figures.
int RunCampaignStudy(const study::Study& study, const std::string& dir, const RunOptions& options,
                     report::Provenance provenance);

}  // namespace tumbledock::app
