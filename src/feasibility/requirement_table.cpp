#include "feasibility/requirement_table.h"

#include <algorithm>
#include <limits>

namespace tumbledock::feasibility {
namespace {

std::vector<Requirement> EmptyRows(const Capacities& c) {
  return {
      {"wheel_momentum", "N·m·s",
       std::string("peak demanded wheel momentum ") +
           (c.box_envelope ? "max_i |h_w,i| (box envelope)" : "|h_w| (ball envelope)") +
           " of the cases that capture vs H_max",
       c.wheel_momentum},
      {"wheel_torque", "N·m",
       "peak wheel torque max_i |τ_w,i| of the cases that capture vs the per-wheel limit",
       c.wheel_torque},
      {"thrust_per_axis", "N",
       "peak thrust max_i |F_C,i| of the cases that capture vs the per-axis limit",
       c.thrust_per_axis},
      {"capture_time", "s", "confirmed capture time vs the latest acceptable (every case must capture)",
       c.capture_time},
      {"delta_v", "m/s", "approach delta-v ∫|F|/m dt of the cases that capture vs the budget",
       c.delta_v},
  };
}

bool Exceeds(const std::optional<double>& demand, const std::optional<double>& capacity) {
  return demand && capacity && *demand > *capacity;
}

}  // namespace

RequirementTable BuildRequirementTable(const std::vector<EvidenceRecord>& evidence,
                                       const Capacities& c) {
  RequirementTable t;
  t.rows = EmptyRows(c);
  Requirement& momentum = t.rows[0];
  Requirement& torque = t.rows[1];
  Requirement& thrust = t.rows[2];
  Requirement& capture = t.rows[3];
  Requirement& delta_v = t.rows[4];
  std::vector<const EvidenceRecord*> failed;
  for (const EvidenceRecord& r : evidence) {
    ++t.records;
    if (!r.captured) {
      failed.push_back(&r);
      capture.ObserveUnbounded(r.label, "did not capture (" + r.not_captured_reason + ")");
      continue;
    }
    ++t.captured;
    constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();  // not observed
    momentum.Observe(r.peak_wheel_momentum.value_or(kUnknown), r.label);
    torque.Observe(r.peak_wheel_torque.value_or(kUnknown), r.label);
    thrust.Observe(r.peak_thrust.value_or(kUnknown), r.label);
    capture.Observe(r.capture_time.value_or(kUnknown), r.label);
    delta_v.Observe(r.delta_v.value_or(kUnknown), r.label);
  }
  NonCaptureSummary& n = t.not_captured;
  n.count = static_cast<long>(failed.size());
  for (const EvidenceRecord* r : failed) {
    ++n.reasons[r->not_captured_reason];
    ++n.diagnoses[r->diagnosis_reason.empty() ? std::string("unknown") : r->diagnosis_reason];
    if (Exceeds(r->peak_wheel_momentum, c.wheel_momentum)) ++n.exceeds["wheel_momentum"];
    if (Exceeds(r->peak_wheel_torque, c.wheel_torque)) ++n.exceeds["wheel_torque"];
    if (Exceeds(r->peak_thrust, c.thrust_per_axis)) ++n.exceeds["thrust_per_axis"];
    if (Exceeds(r->delta_v, c.delta_v)) ++n.exceeds["delta_v"];
  }
  // Largest wheel demand first; a stable sort keeps the evidence order among equals.
  std::stable_sort(failed.begin(), failed.end(), [](const EvidenceRecord* a, const EvidenceRecord* b) {
    return a->peak_wheel_momentum.value_or(-1.0) > b->peak_wheel_momentum.value_or(-1.0);
  });
  for (std::size_t i = 0; i < failed.size() && i < NonCaptureSummary::kWorstListed; ++i) {
    n.worst.push_back(failed[i]->label);
  }
  for (Requirement& row : t.rows) row.NoteNotCaptured(n);
  return t;
}

}  // namespace tumbledock::feasibility
