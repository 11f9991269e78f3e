#pragma once
/// The feasibility study's wheel recommendation, from all captured demands of its evidence
/// (feasibility/evidence.h):
///
///   H_rec = margin × max over capturing records of the peak demanded wheel momentum  [N·m·s]
///   τ_rec = margin × max over capturing records of the peak wheel torque             [N·m]
///
/// with margin = /search/sizing/margin (default 1.2). A record that does not capture is never
/// sized for (no wheel makes it capture: feasibility/requirements.h). `set_by` is the record of
/// the largest captured momentum demand: the worst captured case, which the verification
/// (feasibility/wheel_verification.h) re-simulates with the recommended wheel. The sizing part's
/// own search result stays in its sub-report; this is the study's recommendation.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "feasibility/evidence.h"

namespace tumbledock::feasibility {

struct WheelRecommendation {
  double margin = 1.2;                              ///< [-]
  std::optional<double> required_wheel_momentum;    ///< largest captured demand [N·m·s]
  std::optional<double> recommended_wheel_momentum; ///< margin × required [N·m·s]
  std::optional<double> required_wheel_torque;      ///< [N·m]
  std::optional<double> recommended_wheel_torque;   ///< [N·m]
  std::string set_by;                               ///< label of the worst captured record
  std::string torque_set_by;
  std::optional<EvidenceRecord> worst_captured;     ///< the record set_by names
  std::optional<EvidenceRecord> worst_torque_captured;  ///< the record torque_set_by names
  long captured_records = 0;                        ///< records the maximum is taken over
  bool Available() const { return recommended_wheel_momentum.has_value(); }
};

/// None available (Available() false) when no record captures.
WheelRecommendation RecommendWheel(const std::vector<EvidenceRecord>& evidence, double margin);

}  // namespace tumbledock::feasibility
