#include "feasibility/part_quality.h"

#include <algorithm>
#include <cmath>

#include "analysis/statistics.h"

namespace tumbledock::feasibility {
namespace {

PartQuality WithNumericalFailures(const std::vector<EvidenceRecord>& evidence,
                                  const std::string& source) {
  PartQuality q;
  const auto [failed, riccati] = NumericalFailures(evidence, source);
  CheckNumericalFailures(failed, riccati, &q);
  return q;
}

std::optional<double> Finite(double x) {
  return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}

}  // namespace

std::pair<long, long> NumericalFailures(const std::vector<EvidenceRecord>& evidence,
                                        const std::string& source) {
  long failed = 0, riccati = 0;
  for (const EvidenceRecord& r : evidence) {
    if (r.source != source) continue;
    failed += r.numerical_failure ? 1 : 0;
    riccati += r.riccati_failures;
  }
  return {failed, riccati};
}

PartQuality SimulationQuality(const std::vector<EvidenceRecord>& evidence,
                              const std::string& source) {
  return WithNumericalFailures(evidence, source);
}

PartQuality CampaignQuality(const analysis::CampaignRun& run, long planned,
                            const std::vector<EvidenceRecord>& evidence,
                            const std::string& source) {
  PartQuality q = WithNumericalFailures(evidence, source);
  // The report's summary (analysis/statistics.h), so the gate judges the interval it shows.
  const nlohmann::json summary = analysis::Summarise(run.Records(), planned);
  const nlohmann::json& f = summary["feasible_fraction"];
  CheckCampaign(f.value("lower_95", 0.0), f.value("upper_95", 1.0),
                summary.value("finished_cases", 0L), &q);
  return q;
}

PartQuality SearchQuality(const search::WorstCaseResult& reported,
                          const search::WorstCaseResult& search,
                          std::optional<double> campaign_largest_in_set,
                          const std::vector<EvidenceRecord>& evidence,
                          const std::string& source) {
  PartQuality q = WithNumericalFailures(evidence, source);
  std::optional<double> margin_over_random;
  if (search.random_worst) {
    margin_over_random = Finite(search.search.value - search.search.random_best_value);
  }
  CheckSearch(reported.worst.peak_demanded_wheel_momentum, campaign_largest_in_set,
              margin_over_random, search.stop_reason, &q);
  return q;
}

PartQuality BoundaryQuality(const boundary::BoundaryRun& run,
                            const std::vector<EvidenceRecord>& evidence,
                            const std::string& source) {
  PartQuality q = WithNumericalFailures(evidence, source);
  std::optional<double> lo, hi;
  for (const boundary::BoundaryPoint& p : run.points) {
    if (!p.HasRoot() || !std::isfinite(p.root.root)) continue;
    lo = lo ? std::min(*lo, p.root.root) : p.root.root;
    hi = hi ? std::max(*hi, p.root.root) : p.root.root;
  }
  std::optional<double> range;
  if (lo) range = *hi - *lo;
  std::optional<double> cv_rms;
  if (run.fit && run.fit->cv_rms) cv_rms = Finite(*run.fit->cv_rms);
  std::optional<double> correct_fraction;
  if (!run.verification_rounds.empty()) correct_fraction = Finite(run.Verification().CorrectFraction());
  CheckBoundary(cv_rms, range, correct_fraction, &q);
  CheckBoundaryPoints(run.points_checked, run.points_unresolved, &q);
  return q;
}

}  // namespace tumbledock::feasibility
