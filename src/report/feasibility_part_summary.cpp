// The key numbers of each part for the composite feasibility report (report/feasibility_output.h).
#include <algorithm>
#include <cstdio>

#include "report/feasibility_output.h"

namespace tumbledock::report {
namespace {

using nlohmann::json;

/// Key numbers of a simulation part (its full result is in its own report.json).
json SimulationSummary(const json& r) {
  return json{{"status", r["status"]},
              {"captured", r["captured"]},
              {"capture_time_s", r["capture_time_s"]},
              {"peak_wheel_momentum_Nms", r["peak_wheel_momentum"]},
              {"peak_wheel_momentum_per_wheel_Nms", r["peak_wheel_momentum_per_wheel"]},
              {"peak_wheel_torque_Nm", r["peak_wheel_torque"]},
              {"peak_thrust_N", r["peak_thrust"]},
              {"delta_v_m_s", r["delta_v"]},
              {"not_captured_reason", r.contains("diagnosis") ? r["diagnosis"].value("message", json(""))
                                                              : json("")}};
}

json WorstCaseSummary(const json& r) {
  const json& w = r["worst"];
  return json{{"worst_peak_demanded_wheel_momentum_Nms", w["peak_demanded_wheel_momentum"]},
              {"worst_peak_wheel_torque_Nm", w["peak_wheel_torque"]},
              {"worst_captured", w["captured"]},
              {"worst_capture_time_s", w["capture_time"]},
              {"worst_status", w["status"]},
              {"worst_parameters", w["parameters"]},
              {"evaluations", r["evaluations"]},
              {"stop_reason", r["stop_reason"]},
              {"physical_lower_bound_Nms", r.value("physical_lower_bound", json())}};
}

json SizingSummary(const json& r) {
  return json{{"required_wheel_momentum_Nms", r["required_wheel_momentum"]},
              {"recommended_wheel_momentum_Nms", r["recommended_wheel_momentum"]},
              {"required_wheel_torque_Nm", r["required_wheel_torque"]},
              {"recommended_wheel_torque_Nm", r["recommended_wheel_torque"]},
              {"sizing_margin", r["margin"]},
              {"physical_lower_bound_Nms", r["physical_lower_bound"]},
              {"verified_with_recommended_wheel", r["verification"]["verified"]},
              {"worst_case_captures", r["verification"].value("worst_case_captures", false)},
              {"evaluations", r["evaluations"]},
              {"note", "the sizing search's own worst point, which need not capture; the "
                       "study's recommendation is result.wheel_recommendation (all captured "
                       "demands of the run)"}};
}

json SensitivitySummary(const json& r) {
  json out{{"simulations", r["simulations"]},
           {"estimator", r["estimator"]},
           {"base_samples", r["base_samples"]}};
  // The two largest total indices of each output, as "input: S_T (S_1)".
  for (const json& d : r["drivers"]) {
    const std::string key = "driver_of_" + d["output"].get<std::string>();
    char text[160];
    std::snprintf(text, sizeof text, "%s: S_T %.2f (S_1 %.2f)", d["input"].get<std::string>().c_str(),
                  d["total"].get<double>(), d["first"].get<double>());
    if (!out.contains(key)) out[key] = json::array();
    out[key].push_back(text);
  }
  return out;
}

json BoundarySummary(const json& r) {
  const json& b = r["boundary"];
  const json check = r.value("independent_check", json::object());
  json out{{"points_with_root", b["points_with_root"]},
           {"censored_points", b["censored_points"]},
           {"physical_bound_deg_s", b["physical_bound_deg_s"]},
           {"fit_status", r["fit"].value("status", std::string(""))},
           {"verification_correct_fraction", r["verification"].value("correct_fraction", json())},
           {"points_checked", check.value("points_checked", json())},
           {"points_corrected", check.value("points_corrected", json())},
           {"points_unresolved", check.value("points_unresolved", json())},
           {"simulations", r.value("simulations", json())}};
  // Refinement (boundary_study.h): the rounds verified and the points their failures added.
  const json rounds = r["verification"].value("rounds", json::array());
  long added = 0;
  for (const json& v : rounds) added += v.value("points_added", 0L);
  out["verification_rounds"] = rounds.size();
  out["points_added_by_refinement"] = added;
  json crit = json::array();
  for (const json& p : r["points"]) {
    if (p["omega_crit"].is_number()) crit.push_back(p["omega_crit"]);
  }
  if (!crit.empty()) {
    double lo = crit[0].get<double>(), hi = lo;
    for (const json& c : crit) {
      lo = std::min(lo, c.get<double>());
      hi = std::max(hi, c.get<double>());
    }
    out["omega_crit_min_deg_s"] = lo;
    out["omega_crit_max_deg_s"] = hi;
  }
  return out;
}

json CampaignSummary(const json& r) {
  const json& sm = r["summary"];
  json out{{"cases", sm["planned_cases"]},
           {"status_counts", sm["status_counts"]},
           {"captured_cases", sm.value("captured", json())},
           {"peak_wheel_momentum_Nms", sm["peak_wheel_momentum"].value("quantiles", json::object())},
           {"correlation_with_peak_wheel_momentum", sm["correlation_with_peak_wheel_momentum"]},
           {"not_captured_reasons", sm.value("reason_text", json(""))}};
  if (sm["worst_case"].is_object()) out["worst_case_index"] = sm["worst_case"].value("index", json());
  return out;
}

}  // namespace

json PartSummary(const std::string& kind, const json& result) {
  if (kind == "simulation") return SimulationSummary(result);
  if (kind == "montecarlo") return CampaignSummary(result);
  if (kind == "worstcase") return WorstCaseSummary(result);
  if (kind == "sizing") return SizingSummary(result);
  if (kind == "boundary") return BoundarySummary(result);
  if (kind == "sensitivity") return SensitivitySummary(result);
  return json::object();
}

}  // namespace tumbledock::report
