#include "feasibility/feasibility_outcome.h"

#include <algorithm>
#include <sstream>

#include "feasibility/verdict_sentence.h"

namespace tumbledock::feasibility {
namespace {

const PartOutcome* FindPart(const std::vector<PartOutcome>& parts, const std::string& name) {
  for (const PartOutcome& p : parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

/// "" when the part ran, else why it did not ("the boundary part was skipped: ...").
std::string WhyNotRan(const std::vector<PartOutcome>& parts, const std::string& name) {
  const PartOutcome* p = FindPart(parts, name);
  if (p == nullptr) return "the study has no " + name + " part";
  if (p->status == PartStatus::kRan) return "";
  return "the " + name + " part " + (p->status == PartStatus::kSkipped ? "was skipped" : "failed") +
         (p->message.empty() ? "" : ": " + p->message);
}

}  // namespace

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

  const std::string no_campaign = WhyNotRan(out->parts, "montecarlo");
  out->success = EstimateSuccessProbability(out->evidence, "montecarlo", capacities,
                                            no_campaign.empty(), no_campaign);

  // The smallest wheel: the largest captured demands themselves, checked on the cases that set
  // them (the torque's case only when it is another one).
  RemedyInputs in;
  const WheelRecommendation& w = out->wheel;
  auto exact_check = [&](const EvidenceRecord& r) {
    ++out->simulations;
    ++out->remedy_simulations;
    return VerifyWheel(simulation, r.parameters, kExactWheelFactor * *w.required_wheel_momentum,
                       w.required_wheel_torque
                           ? std::optional<double>(kExactWheelFactor * *w.required_wheel_torque)
                           : std::nullopt,
                       assumed_misalignment_follows_true);
  };
  if (w.worst_captured && w.required_wheel_momentum) {
    in.exact_wheel_momentum_case = exact_check(*w.worst_captured);
    if (w.worst_torque_captured && w.torque_set_by != w.set_by) {
      in.exact_wheel_torque_case = exact_check(*w.worst_torque_captured);
    }
  }
  in.table = &out->table;
  in.margin_required = feasibility.margin_required;
  in.current = capacities;
  in.wheel = &out->wheel;
  in.boundary = out->boundary ? &*out->boundary : nullptr;
  in.boundary_missing = out->boundary ? "" : WhyNotRan(out->parts, "boundary");
  if (!out->boundary && in.boundary_missing.empty()) {
    in.boundary_missing = "the boundary part ran but left no points";
  }
  in.thrust_lifted = !scenario::ControllerScalesIntoLimits(simulation.control);
  in.spin_max_deg_s = out->spin_max_deg_s;
  in.misalignment_max_mm = out->misalignment_max_mm;
  out->remedies = FindRemedies(in);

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
  out->verdict_sentence = VerdictSentence(out->assessment.verdict, out->LowConfidence(),
                                          out->success, out->drivers, out->remedies);
}

}  // namespace tumbledock::feasibility
