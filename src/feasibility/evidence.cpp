#include "feasibility/evidence.h"

#include <cmath>

#include "analysis/diagnosis_json.h"
#include "analysis/json_values.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

std::optional<double> NumberAt(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

bool IsNumericalFailure(const std::string& status) {
  return status == "riccati_failure" || status == "diverged";
}

/// The fields every source shares, from run metrics with MODEL.md's names.
void FillFromMetrics(const json& m, bool box_envelope, EvidenceRecord* r) {
  r->captured = m.value("captured", false);
  if (r->captured) r->capture_time = NumberAt(m, "capture_time_s");
  r->peak_wheel_momentum =
      NumberAt(m, box_envelope ? "peak_wheel_momentum_per_wheel" : "peak_wheel_momentum");
  r->peak_wheel_torque = NumberAt(m, "peak_wheel_torque");
  r->peak_thrust = NumberAt(m, "peak_thrust");
  r->delta_v = NumberAt(m, "delta_v");
}

void Finish(EvidenceRecord* r, bool runaway) {
  r->numerical_failure = IsNumericalFailure(r->status);
  if (!r->captured) r->not_captured_reason = NotCapturedReason(r->status, runaway);
}

}  // namespace

json EvidenceRecord::ToJson() const {
  return json{{"source", source},
              {"label", label},
              {"parameters", parameters},
              {"status", status},
              {"captured", captured},
              {"capture_time_s", analysis::ValueOrNull(capture_time)},
              {"not_captured_reason", not_captured_reason},
              {"diagnosis_reason", diagnosis_reason},
              {"peak_wheel_momentum_Nms", analysis::ValueOrNull(peak_wheel_momentum)},
              {"peak_wheel_torque_Nm", analysis::ValueOrNull(peak_wheel_torque)},
              {"peak_thrust_N", analysis::ValueOrNull(peak_thrust)},
              {"delta_v_m_s", analysis::ValueOrNull(delta_v)},
              {"numerical_failure", numerical_failure},
              {"riccati_failures", riccati_failures}};
}

std::string NotCapturedReason(const std::string& status, bool runaway) {
  if (runaway || status == "stopped_above_wheel_momentum") {
    return "runaway (stopped above the wheel-momentum cap)";
  }
  if (status == "not_captured") return "time limit";
  if (status == "riccati_failure") return "no stabilising Riccati solution";
  if (status == "diverged") return "diverged";
  return status.empty() ? "unknown" : status;
}

EvidenceRecord FromRunMetrics(const sim::RunMetrics& m, const std::string& source,
                              bool box_envelope) {
  const auto finite = [](double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; };
  EvidenceRecord r;
  r.source = source;
  r.label = source;
  r.status = sim::ToString(m.status);
  r.captured = m.captured;
  if (r.captured) r.capture_time = finite(m.capture_time);
  r.peak_wheel_momentum =
      finite(box_envelope ? m.peak_wheel_momentum_per_wheel : m.peak_wheel_momentum);
  r.peak_wheel_torque = finite(m.peak_wheel_torque);
  r.peak_thrust = finite(m.peak_thrust);
  r.delta_v = finite(m.delta_v);
  r.riccati_failures = m.riccati_failures;
  if (!r.captured) r.diagnosis_reason = sim::ToString(m.diagnosis.reason);
  Finish(&r, false);
  return r;
}

EvidenceRecord FromCampaignRecord(const json& record, const std::string& source,
                                  bool box_envelope) {
  EvidenceRecord r;
  r.source = source;
  r.label = source + " case " + record.value("index", json(-1)).dump();
  r.parameters = record.value("parameters", json::object());
  r.status = record.value("status", std::string(""));
  // An error record (analysis/campaign.h: the case threw) has "metrics": null.
  const json metrics = record.contains("metrics") && record["metrics"].is_object()
                           ? record["metrics"]
                           : json::object();
  FillFromMetrics(metrics, box_envelope, &r);
  r.riccati_failures = metrics.value("riccati_failures", 0L);
  if (!r.captured) r.diagnosis_reason = analysis::DiagnosisReasonOf(metrics);
  Finish(&r, false);
  return r;
}

EvidenceRecord FromSearchEvaluation(const json& e, const std::string& source) {
  EvidenceRecord r;
  r.source = source;
  r.label = source + " evaluation " + e.value("index", json(-1)).dump() + " (" +
            e.value("phase", std::string("?")) + ")";
  r.parameters = e.value("parameters", json::object());
  r.status = e.value("status", std::string(""));
  r.captured = e.value("captured", false);
  if (r.captured) r.capture_time = NumberAt(e, "capture_time");
  r.peak_wheel_momentum = NumberAt(e, "peak_demanded_wheel_momentum");
  r.peak_wheel_torque = NumberAt(e, "peak_wheel_torque");
  if (!r.captured && e.contains("diagnosis_reason") && e["diagnosis_reason"].is_string()) {
    r.diagnosis_reason = e["diagnosis_reason"].get<std::string>();
  }
  Finish(&r, e.value("runaway", false));
  // The optimiser marks a non-finite objective as failed even when the status does not say so.
  r.numerical_failure = r.numerical_failure || e.value("failed", false);
  return r;
}

}  // namespace tumbledock::feasibility
