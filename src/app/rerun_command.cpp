#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "analysis/campaign.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "app/progress_printer.h"
#include "app/run_job.h"
#include "core/error.h"
#include "scenario/case_parameters.h"

namespace tumbledock::app {

namespace fs = std::filesystem;

int Rerun(const RerunOptions& options) {
  report::Provenance provenance;
  provenance.start = std::chrono::system_clock::now();
  const std::string study_path = (fs::path(options.campaign_dir) / analysis::kStudyCopyFile).string();
  if (!fs::exists(study_path)) {
    throw ConfigError(options.campaign_dir, "",
                      "not a campaign folder: " + study_path + " does not exist");
  }
  const study::Study campaign = study::LoadStudy(study_path);
  if (!campaign.IsCampaign()) {
    throw ConfigError(study_path, "/kind", "rerun needs a montecarlo or sweep study");
  }
  if (options.case_index < 0 || options.case_index >= campaign.campaign.cases) {
    throw ConfigError(study_path, "/campaign/cases",
                      "case " + std::to_string(options.case_index) + " does not exist: the "
                      "campaign has cases 0.." + std::to_string(campaign.campaign.cases - 1));
  }
  const analysis::CaseSampler sampler(campaign.campaign);
  const scenario::CaseParameters parameters = sampler.Case(options.case_index);
  const std::string name = campaign.name + "-case-" + std::to_string(options.case_index);
  const study::SimulationJob job{scenario::ApplyCaseParameters(
      campaign.simulation, parameters, campaign.assumed_misalignment_follows_true)};

  // The stored record of this case, if the campaign got that far.
  nlohmann::json stored = nullptr;
  std::string stored_line;
  {
    std::ifstream in(fs::path(options.campaign_dir) / analysis::kJournalFile);
    std::string line;
    while (std::getline(in, line)) {
      const std::optional<analysis::CaseRecord> r = analysis::ParseRecord(line);
      if (r && r->index == options.case_index) {
        stored_line = line;
        stored = nlohmann::json::parse(line);
        break;
      }
    }
  }
  const std::string dir = options.out_dir.empty()
                              ? (fs::path(options.campaign_dir) /
                                 ("case-" + std::to_string(options.case_index))).string()
                              : options.out_dir;
  // Claimed like a run's folder (app/output_folder.h): checked, locked, marked.
  const OutputFolder folder(dir, /*resume=*/false, options.force);
  provenance.study_file = study_path;
  provenance.seed = campaign.seed;
  provenance.threads = 1;

  // Run, compare the record it makes with the stored one, then write the report with both.
  RunContext context;
  context.directory = dir;
  context.label = name;
  context.quiet = options.quiet;
  context.progress = ProgressPrinter(name, options.quiet);
  const scenario::SimulationRun run = Run(job, context);
  scenario::CaseOutcome outcome;
  outcome.metrics = run.metrics;
  outcome.wheel_momentum_limit = job.simulation.plant.limits.wheel_momentum;
  // The record the rerun would have written, for a byte comparison with the stored one.
  const analysis::CaseRecord record = analysis::MakeRecord(parameters, outcome);
  const nlohmann::json record_json = nlohmann::json::parse(record.line);
  nlohmann::json campaign_case{{"source", options.campaign_dir},
                               {"index", options.case_index},
                               {"parameters", record_json["parameters"]},
                               {"record", stored.is_object() ? stored : record_json}};
  if (stored.is_object()) campaign_case["matches_record"] = stored_line == record.line;
  provenance.end = std::chrono::system_clock::now();
  const report::OutputTarget target{dir, "simulation", name, campaign.resolved, provenance};
  const report::Written written =
      report::WriteOutputs(target, job, run, nlohmann::json{{"campaign_case", campaign_case}});
  if (!written.warning.empty()) std::cerr << "warning: " << written.warning << "\n";
  if (!options.quiet) {
    std::cerr << name << ": "
              << (stored.is_object() ? (stored_line == record.line ? "matches its record"
                                                                    : "DIFFERS from its record")
                                     : "no stored record to compare with")
              << "\n";
  }
  WriteHumanReport(dir, options.quiet);
  if (stored.is_object() && stored_line != record.line) return kExitFailure;
  return kExitSuccess;
}

}  // namespace tumbledock::app
