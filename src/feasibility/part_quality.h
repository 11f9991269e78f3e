#pragma once
/// The quality gates (feasibility/quality.h) of one part that ran, from its typed outcome. The
/// numerical failures are counted over the part's evidence records.
#include <optional>
#include <string>
#include <vector>

#include "analysis/campaign.h"
#include "boundary/boundary_study.h"
#include "feasibility/evidence.h"
#include "feasibility/quality.h"
#include "search/worst_case_check.h"

namespace tumbledock::feasibility {

/// {failed runs, Riccati failures inside runs} of the records of `source`.
std::pair<long, long> NumericalFailures(const std::vector<EvidenceRecord>& evidence,
                                        const std::string& source);

/// Part nominal: its run's numerical failures.
PartQuality SimulationQuality(const std::vector<EvidenceRecord>& evidence,
                              const std::string& source);
/// Part montecarlo: the feasible fraction's interval over the finished cases (of `planned`).
PartQuality CampaignQuality(const analysis::CampaignRun& run, long planned,
                            const std::vector<EvidenceRecord>& evidence, const std::string& source);
/// Parts worstcase and sizing: search ≥ sampling against the campaign's largest demand over the
/// same set and against the search's own random comparison; the stop reason. `reported` is the
/// worst case the part reports (the check's when it found a worse one), `search` the search.
PartQuality SearchQuality(const search::WorstCaseResult& reported,
                          const search::WorstCaseResult& search,
                          std::optional<double> campaign_largest_in_set,
                          const std::vector<EvidenceRecord>& evidence, const std::string& source);
/// Part boundary: the fit's cross-validated error against the spread of the critical spins,
/// the independent verification and the points' own checks.
PartQuality BoundaryQuality(const boundary::BoundaryRun& run,
                            const std::vector<EvidenceRecord>& evidence, const std::string& source);

}  // namespace tumbledock::feasibility
