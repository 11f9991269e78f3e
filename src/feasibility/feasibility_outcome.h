#pragma once
/// The outcome of a feasibility study, before any output is written: what each part did, the
/// one body of evidence, and what follows from it — the requirement table, the wheel
/// recommendation with its verification, the verdict and its confidence.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "feasibility/boundary_summary.h"
#include "feasibility/driver.h"
#include "feasibility/evidence.h"
#include "feasibility/feasibility_settings.h"
#include "feasibility/mission_range.h"
#include "feasibility/quality.h"
#include "feasibility/remedies.h"
#include "feasibility/requirement_table.h"
#include "feasibility/requirements.h"
#include "feasibility/success_probability.h"
#include "feasibility/wheel_recommendation.h"
#include "feasibility/wheel_verification.h"
#include "scenario/simulation_spec.h"

namespace tumbledock::feasibility {

enum class PartStatus { kRan, kSkipped, kFailed };
const char* ToString(PartStatus status);

struct PartOutcome {
  std::string name;         ///< nominal, montecarlo, worstcase, boundary, sizing (its folder)
  std::string kind;         ///< the study kind it runs
  std::string description;
  PartStatus status = PartStatus::kSkipped;
  std::string message;      ///< why skipped or failed; a negative finding of a part that ran
  /// The part's own report (in its folder): its key numbers and files, as written.
  nlohmann::json summary = nlohmann::json::object();
  nlohmann::json files = nlohmann::json::object();
  long evidence_records = 0;
  std::optional<long> cases_in_search_set;        ///< montecarlo, when the study has a search
  std::optional<long> warm_starts_from_campaign;  ///< worstcase and sizing
  std::optional<double> campaign_largest_in_set;  ///< worstcase and sizing [N·m·s]
  PartQuality quality;
  double wall_time = 0.0;  ///< [s]
};

struct FeasibilityOutcome {
  std::vector<PartOutcome> parts;        ///< in the order they ran
  std::vector<EvidenceRecord> evidence;  ///< every run of every part, in part order
  RequirementTable table;
  WheelRecommendation wheel;
  std::optional<WheelVerification> verification;
  Assessment assessment;                 ///< verdict; its reason ends with the recommendation
  double margin_required = 0.0;
  std::vector<std::string> low_confidence;  ///< "part (reasons)" of each part with low quality
  /// Set by the composition before Conclude: the boundary part's points (none: it did not run),
  /// the study's largest spin and misalignment (what a restriction is compared with), the
  /// sensitivity part's drivers (empty: none ran).
  std::optional<BoundarySummary> boundary;
  MissionMaximum spin_max_deg_s, misalignment_max_mm;
  std::vector<Driver> drivers;
  /// Set by Conclude: P(success) over the Monte Carlo cases, the remedies (their checks are
  /// among `simulations`) and the verdict sentence (feasibility/verdict_sentence.h).
  SuccessProbability success;
  Remedies remedies;
  std::string verdict_sentence;
  long simulations = 0;           ///< every simulation of the study
  long remedy_simulations = 0;    ///< of them, the exact wheel's checks (remedies.h)
  long boundary_simulations = 0;  ///< of them, the boundary's (not evidence)
  long sensitivity_simulations = 0;  ///< of them, the sensitivity part's (not evidence)
  bool LowConfidence() const { return !low_confidence.empty(); }
};

/// Simulations Conclude makes at most: the recommended wheel's verification and the exact wheel
/// re-simulated on the momentum's and the torque's cases.
inline constexpr long kConclusionSimulations = 3;

/// What the evidence says: the requirement table against the mission's capacities, the wheel
/// (margin × the largest captured demand, verified by re-simulating the case that set it), the
/// probability of success, the remedies (the exact wheel re-simulated), the verdict with, from
/// the parts' quality, its confidence, and the verdict sentence. Fills every field it documents
/// as set by Conclude.
void Conclude(const scenario::SimulationSpec& simulation, const FeasibilitySpec& feasibility,
              double sizing_margin, bool assumed_misalignment_follows_true,
              FeasibilityOutcome* outcome);

/// "recommended wheel H_max = …" or why there is none, with the verification's finding.
std::string RecommendationSentence(const WheelRecommendation& w,
                                   const std::optional<WheelVerification>& v);

}  // namespace tumbledock::feasibility
