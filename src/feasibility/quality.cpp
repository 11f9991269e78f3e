#include "feasibility/quality.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tumbledock::feasibility {
namespace {

std::string Num(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

}  // namespace

const std::vector<std::string>& BadStopReasons() {
  static const std::vector<std::string> kReasons = {"failure", "forced stop", "roundoff",
                                                    "out of memory", "invalid"};
  return kReasons;
}

nlohmann::json PartQuality::ToJson() const {
  return nlohmann::json{{"status", ok ? "ok" : "low"}, {"reasons", reasons}};
}

void CheckNumericalFailures(long failed_runs, long riccati_failures, PartQuality* q) {
  if (failed_runs > kMaxNumericalFailures) {
    q->Low(std::to_string(failed_runs) + " runs ended in a numerical failure (Riccati failure or "
           "divergence; allowed " + std::to_string(kMaxNumericalFailures) + ")");
  }
  if (riccati_failures > kMaxNumericalFailures) {
    q->Low(std::to_string(riccati_failures) + " control steps found no stabilising Riccati "
           "solution (allowed " + std::to_string(kMaxNumericalFailures) + ")");
  }
}

void CheckBoundaryPoints(long checked, long unresolved, PartQuality* q) {
  if (checked == 0) {
    q->Low("no boundary point was checked independently");
  } else if (unresolved > 0) {
    q->Low(std::to_string(unresolved) + " of " + std::to_string(checked) +
           " boundary points still have a counterexample after their corrections: their critical "
           "spin is an upper bound only");
  }
}

void CheckBoundary(std::optional<double> cv_rms, std::optional<double> omega_crit_range,
                   std::optional<double> correct_fraction, PartQuality* q) {
  if (!cv_rms || !omega_crit_range) {
    q->Low("no cross-validated fit of the critical spin");
  } else if (!(*omega_crit_range > 0.0)) {
    q->Low("the critical spins do not vary: the fit's cv_rms cannot be judged");
  } else {
    const double relative = *cv_rms / *omega_crit_range;
    if (!(relative <= kBoundaryMaxRelativeCvRms)) {
      q->Low("fit cv_rms " + Num(*cv_rms) + " deg/s is " + Num(100.0 * relative) +
             " % of the critical-spin range " + Num(*omega_crit_range) + " deg/s (allowed " +
             Num(100.0 * kBoundaryMaxRelativeCvRms) + " %)");
    }
  }
  if (!correct_fraction) {
    q->Low("no independent verification of the boundary");
  } else if (!(*correct_fraction >= kBoundaryMinCorrectFraction)) {
    q->Low("verification correct fraction " + Num(*correct_fraction) + " < " +
           Num(kBoundaryMinCorrectFraction));
  }
}

void CheckCampaign(double lower, double upper, long cases, PartQuality* q) {
  const double width = upper - lower;
  if (!(width <= kCampaignMaxIntervalWidth)) {
    q->Low("95 % interval of the feasible fraction [" + Num(lower) + ", " + Num(upper) +
           "] is " + Num(width) + " wide with " + std::to_string(cases) + " cases (allowed " +
           Num(kCampaignMaxIntervalWidth) + ")");
  }
}

void CheckSearch(double worst_found, std::optional<double> campaign_largest,
                 std::optional<double> margin_over_random, const std::string& stop_reason,
                 PartQuality* q) {
  if (campaign_largest) {
    const double slack = kSearchMarginTolerance * std::max(1.0, std::abs(*campaign_largest));
    if (worst_found - *campaign_largest < -slack) {
      q->Low("worst case found " + Num(worst_found) + " N·m·s is below the campaign's largest " +
             Num(*campaign_largest) + " N·m·s over the same set");
    }
  }
  if (margin_over_random && *margin_over_random < 0.0) {
    q->Low("the search is " + Num(-*margin_over_random) +
           " behind random sampling of the same budget (objective)");
  }
  for (const std::string& bad : BadStopReasons()) {
    if (stop_reason.find(bad) != std::string::npos) {
      q->Low("the search broke off: " + stop_reason);
      break;
    }
  }
}

std::string QualityRules() {
  std::ostringstream o;
  o << "A part's quality is low when: any run fails numerically (allowed "
    << kMaxNumericalFailures << "); boundary: fit cv_rms above "
    << Num(100.0 * kBoundaryMaxRelativeCvRms)
    << " % of the critical-spin range, independent verification correct fraction below "
    << Num(kBoundaryMinCorrectFraction)
    << ", or a boundary point still contradicted by a counterexample; montecarlo: 95 % Clopper-Pearson interval of the "
    << "feasible fraction wider than " << Num(kCampaignMaxIntervalWidth)
    << "; worstcase/sizing: worst case below the campaign's largest demand over the same set or "
       "below its random sample, or a stop reason that is a failure. Any low part makes the "
       "verdict's confidence low.";
  return o.str();
}

}  // namespace tumbledock::feasibility
