#include "feasibility/feasibility_outcome.h"

#include <algorithm>
#include <sstream>

namespace tumbledock::feasibility {

const char* ToString(PartStatus status) {
  switch (status) {
    case PartStatus::kRan: return "ran";
    case PartStatus::kSkipped: return "skipped";
    case PartStatus::kFailed: return "failed";
  }
  return "?";
}

std::string RecommendationSentence(const WheelRecommendation& w,
                                   const std::optional<WheelVerification>& v) {
  std::ostringstream o;
  if (!w.Available()) return "no case captured, so no wheel can be recommended";
  o << "recommended wheel H_max = " << *w.recommended_wheel_momentum << " N·m·s ("
    << w.margin << " × the largest captured demand " << *w.required_wheel_momentum
    << ", set by " << w.set_by << ")";
  if (w.recommended_wheel_torque) o << " and " << *w.recommended_wheel_torque << " N·m per wheel";
  if (v) {
    o << "; " << (v->verified ? "verified" : "NOT verified: " + v->why_not)
      << " when that case is re-simulated with it";
  }
  return o.str();
}

void Conclude(const scenario::SimulationSpec& simulation, const FeasibilitySpec& feasibility,
              double sizing_margin, bool assumed_misalignment_follows_true,
              FeasibilityOutcome* out) {
  const dynamics::ActuatorLimits& limits = simulation.plant.limits;
  Capacities capacities;
  capacities.wheel_momentum = limits.wheel_momentum;
  capacities.wheel_torque = limits.wheel_torque;
  capacities.thrust_per_axis = limits.thrust_per_axis;
  capacities.capture_time = feasibility.capture_time_max;
  capacities.delta_v = feasibility.delta_v_max;
  capacities.box_envelope = limits.envelope == dynamics::WheelEnvelope::kBox;
  out->table = BuildRequirementTable(out->evidence, capacities);

  out->wheel = RecommendWheel(out->evidence, sizing_margin);
  if (out->wheel.Available() && out->wheel.worst_captured) {
    out->verification = VerifyWheel(simulation, out->wheel.worst_captured->parameters,
                                    *out->wheel.recommended_wheel_momentum,
                                    out->wheel.recommended_wheel_torque,
                                    assumed_misalignment_follows_true);
    ++out->simulations;
  }

  out->margin_required = feasibility.margin_required;
  out->assessment = Assess(out->table.rows, out->margin_required);
  // Parts that ran or failed, by name (skipped parts have no quality).
  std::vector<const PartOutcome*> judged;
  for (const PartOutcome& p : out->parts) {
    if (p.status != PartStatus::kSkipped) judged.push_back(&p);
  }
  std::stable_sort(judged.begin(), judged.end(),
                   [](const PartOutcome* a, const PartOutcome* b) { return a->name < b->name; });
  out->low_confidence.clear();
  for (const PartOutcome* p : judged) {
    if (p->quality.ok) continue;
    std::string why;
    for (const std::string& reason : p->quality.reasons) why += (why.empty() ? "" : "; ") + reason;
    out->low_confidence.push_back(p->name + " (" + why + ")");
  }
  out->assessment.reason += "; " + RecommendationSentence(out->wheel, out->verification);
  if (out->LowConfidence()) {
    std::string list;
    for (const std::string& l : out->low_confidence) list += (list.empty() ? "" : ", ") + l;
    out->assessment.reason += "; low confidence: " + list;
  }
}

}  // namespace tumbledock::feasibility
