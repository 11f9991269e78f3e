#pragma once
/// Outputs of a campaign (montecarlo, sweep): the `result` object of report.json and the gnuplot
/// figures — peak wheel momentum per case against H_max (paper Figs. 10, 11, 15, 16), the peak
/// against each varied parameter, feasible/infeasible cases in the plane of the first two varied
/// parameters, and the sweep curve (Fig. 17). Data for the figures: DIR/campaign_cases.dat.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/campaign.h"
#include "analysis/sampling.h"
#include "report/output_target.h"
#include "study/study_job.h"

namespace tumbledock::report {

/// The varied scalar components of a design ("name" or "name[k]" for vectors), in order.
std::vector<std::string> VariedComponents(const analysis::CampaignDesign& design);

/// Writes campaign_cases.dat (one row a record, streamed: `records` is read once) and
/// campaign_plots.gp and runs gnuplot; returns the PNGs written.
std::vector<std::string> PlotCampaign(const std::string& directory, const std::string& title,
                                      const analysis::CampaignDesign& design,
                                      const analysis::RecordSource& records,
                                      std::string* warning);

/// The `result` object of a campaign report (schemas/report.schema.json, campaign_result).
nlohmann::json CampaignResultJson(const analysis::CampaignDesign& design,
                                  const analysis::CampaignRun& run, const nlohmann::json& files);

/// Kinds montecarlo and sweep, once every case has a record (the journal cases.jsonl and the
/// study copy are the campaign's own): the figures and report.json.
Written WriteOutputs(const OutputTarget& target, const study::CampaignJob& job,
                     const analysis::CampaignRun& outcome);

}  // namespace tumbledock::report
