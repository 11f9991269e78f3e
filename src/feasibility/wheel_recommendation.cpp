#include "feasibility/wheel_recommendation.h"

namespace tumbledock::feasibility {

WheelRecommendation RecommendWheel(const std::vector<EvidenceRecord>& evidence, double margin) {
  WheelRecommendation w;
  w.margin = margin;
  for (const EvidenceRecord& r : evidence) {
    if (!r.captured) continue;
    ++w.captured_records;
    // Strictly larger: the first record among equal demands sets it (evidence order).
    if (r.peak_wheel_momentum &&
        (!w.required_wheel_momentum || *r.peak_wheel_momentum > *w.required_wheel_momentum)) {
      w.required_wheel_momentum = r.peak_wheel_momentum;
      w.set_by = r.label;
      w.worst_captured = r;
    }
    if (r.peak_wheel_torque &&
        (!w.required_wheel_torque || *r.peak_wheel_torque > *w.required_wheel_torque)) {
      w.required_wheel_torque = r.peak_wheel_torque;
      w.torque_set_by = r.label;
      w.worst_torque_captured = r;
    }
  }
  if (w.required_wheel_momentum) w.recommended_wheel_momentum = margin * *w.required_wheel_momentum;
  if (w.required_wheel_torque) w.recommended_wheel_torque = margin * *w.required_wheel_torque;
  return w;
}

}  // namespace tumbledock::feasibility
