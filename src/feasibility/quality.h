#pragma once
/// Quality gates of a feasibility study's parts: when a part's numbers are too weak to lean on,
/// its quality is "low" (with the reasons) and the verdict carries confidence "low"
/// (docs/feasibility.md explains each threshold).
///
///   every part   numerical failures (runs ending in a Riccati failure or divergence, and
///                Riccati failures inside runs) ≤ kMaxNumericalFailures
///   boundary     fit cv_rms / (ω_crit,max − ω_crit,min of the points with a root)
///                  ≤ kBoundaryMaxRelativeCvRms
///                result.verification.correct_fraction ≥ kBoundaryMinCorrectFraction
///                every point checked independently, none unresolved (a counterexample left)
///   montecarlo   width of the 95 % Clopper–Pearson interval of the feasible fraction
///                  ≤ kCampaignMaxIntervalWidth
///   worstcase,   worst demand found − largest demand of the campaign over the same set
///   sizing         ≥ −kSearchMarginTolerance·max(1, |campaign|)  (search ≥ sampling), and the
///                same against the search's own random comparison when it ran;
///                stop reason not a failure (kBadStopReasons)
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tumbledock::feasibility {

/// A run that fails numerically says nothing about the demand: none is tolerated.
inline constexpr long kMaxNumericalFailures = 0;
/// The fit's cross-validated error should be a small part of the variation it explains.
inline constexpr double kBoundaryMaxRelativeCvRms = 0.10;
/// At most one in ten independent verification points may contradict the boundary.
inline constexpr double kBoundaryMinCorrectFraction = 0.9;
/// ±0.15 around the feasible fraction: about 40 cases at p = 0.5, enough to tell 0.3 from 0.7.
inline constexpr double kCampaignMaxIntervalWidth = 0.30;
/// Search and campaign evaluate the same point through the same code, but a direction is
/// re-normalised on the way (v/|v|): a few ulp of the demand, relative.
inline constexpr double kSearchMarginTolerance = 1e-9;
/// Stop reasons (substrings of NLopt's, search/optimiser_nlopt.cpp) that mean the search broke off.
const std::vector<std::string>& BadStopReasons();

struct PartQuality {
  bool ok = true;
  std::vector<std::string> reasons;  ///< why low (empty when ok); also notes when ok
  void Low(const std::string& reason) {
    ok = false;
    reasons.push_back(reason);
  }
  /// {status: "ok"|"low", reasons: [...]}.
  nlohmann::json ToJson() const;
};

/// Numerical failures of a part's runs (every part).
void CheckNumericalFailures(long failed_runs, long riccati_failures, PartQuality* q);

/// The boundary: cv_rms of the fit [deg/s] (none: no fit), the range of its critical spins
/// [deg/s], the independent verification's correct fraction (none: not verified).
void CheckBoundary(std::optional<double> cv_rms, std::optional<double> omega_crit_range,
                   std::optional<double> correct_fraction, PartQuality* q);

/// The boundary's points: checked independently, and of them still contradicted by a
/// counterexample after their corrections (boundary/boundary_study.h); any such point is low.
void CheckBoundaryPoints(long checked, long unresolved, PartQuality* q);

/// The campaign: the 95 % interval [lower, upper] of its feasible fraction.
void CheckCampaign(double lower, double upper, long cases, PartQuality* q);

/// A worst-case search: its worst demand, the campaign's largest over the same set (none: no
/// campaign over that set), the search's margin over its own random sample (none: not run), and
/// its stop reason.
void CheckSearch(double worst_found, std::optional<double> campaign_largest,
                 std::optional<double> margin_over_random, const std::string& stop_reason,
                 PartQuality* q);

/// Thresholds as text for report.json and the HTML report.
std::string QualityRules();

}  // namespace tumbledock::feasibility
