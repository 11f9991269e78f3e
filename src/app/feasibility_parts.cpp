#include "app/feasibility_parts.h"

#include <algorithm>

namespace tumbledock::app {
namespace {

using nlohmann::json;

/// The sections each part's kind reads besides the base simulation sections.
const std::vector<std::string>& ComposedSections() {
  static const std::vector<std::string> kSections = {"campaign", "search", "boundary"};
  return kSections;
}

/// Key numbers of a simulation part (its full result is in its own report.json).
json SimulationSummary(const json& r) {
  return json{{"status", r["status"]},
              {"captured", r["captured"]},
              {"capture_time_s", r["capture_time_s"]},
              {"peak_wheel_momentum_Nms", r["peak_wheel_momentum"]},
              {"peak_wheel_momentum_per_wheel_Nms", r["peak_wheel_momentum_per_wheel"]},
              {"peak_wheel_torque_Nm", r["peak_wheel_torque"]},
              {"peak_thrust_N", r["peak_thrust"]},
              {"delta_v_m_s", r["delta_v"]}};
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
           {"correlation_with_peak_wheel_momentum", sm["correlation_with_peak_wheel_momentum"]}};
  if (sm["worst_case"].is_object()) out["worst_case_index"] = sm["worst_case"].value("index", json());
  return out;
}

}  // namespace

std::vector<FeasibilityPart> FeasibilityParts(const study::Study& s) {
  const feasibility::FeasibilityParts& p = s.feasibility.parts;
  return {
      {"nominal", "simulation",
       "The nominal docking of the debris as described, actuator limits lifted: the demands of "
       "the nominal case.",
       true, true, {}},
      {"montecarlo", "montecarlo",
       "Monte Carlo over the uncertainty (the campaign section), actuator limits lifted: the "
       "spread of the demands and the cases that set them.",
       p.montecarlo, true, {"campaign"}},
      {"worstcase", "worstcase",
       "NLopt worst-case search over the search section's uncertain set, limits lifted, started "
       "from the Monte Carlo's worst cases over the same set (warm starts): the largest demanded "
       "wheel momentum found and the point that demands it. Every evaluation is evidence.",
       p.worstcase, true, {"search"}},
      {"boundary", "boundary",
       "The critical debris spin at which the worst case first saturates H_max, over the boundary "
       "section's coordinates (H_max kept: the boundary is where it is reached).",
       p.boundary, false, {"search", "boundary"}},
      {"sizing", "sizing",
       "The sizing search (warm-started like the worst case): its own worst point and the wheel "
       "that point needs, verified by re-simulation. Its evaluations are evidence; the study's "
       "recommendation is the wheel recommendation above, from all captured demands.",
       p.sizing, true, {"search"}},
  };
}

std::string MissingSection(const study::Study& s, const FeasibilityPart& part) {
  for (const std::string& section : part.sections) {
    if (!s.resolved.contains(section)) return section;
  }
  return "";
}


json PartStudyJson(const study::Study& s, const std::string& part, const std::string& kind,
                   bool lift_limits) {
  json doc = s.resolved;
  doc["kind"] = kind;
  doc["name"] = s.name + "-" + part;
  doc["description"] = "Part '" + part + "' of the feasibility study " + s.name + ".";
  doc.erase("feasibility");
  const std::vector<FeasibilityPart> parts = FeasibilityParts(s);
  std::vector<std::string> keep;
  for (const FeasibilityPart& p : parts) if (p.name == part) keep = p.sections;
  for (const std::string& section : ComposedSections()) {
    if (std::find(keep.begin(), keep.end(), section) == keep.end()) doc.erase(section);
  }
  // Only the sizing part reads the sizing settings of the shared search section, and only the
  // searches over the whole set start from its points (the boundary fixes the spin).
  if (kind != "sizing" && doc.contains("search")) doc["search"].erase("sizing");
  if (kind != "sizing" && kind != "worstcase" && doc.contains("search")) {
    doc["search"].erase("warm_starts");
  }
  // The boundary fixes the spin magnitude and its coordinates at each point: the rest of the set
  // is what its inner worst case is taken over (study.cpp reads it the same way).
  if (kind == "boundary" && doc.contains("search") && doc["search"].contains("uncertain")) {
    json& uncertain = doc["search"]["uncertain"];
    uncertain.erase("debris_spin_deg_s");
    for (auto it = doc["boundary"]["coordinates"].begin(); it != doc["boundary"]["coordinates"].end(); ++it) {
      uncertain.erase(it.key());
    }
  }
  if (lift_limits) {
    doc["actuators"]["wheel_momentum_max_Nms"] = nullptr;
    doc["actuators"]["wheel_torque_max_Nm"] = nullptr;
    doc["actuators"]["thrust_max_N"] = nullptr;
  }
  return doc;
}


json PartSummary(const std::string& kind, const json& result) {
  if (kind == "simulation") return SimulationSummary(result);
  if (kind == "montecarlo") return CampaignSummary(result);
  if (kind == "worstcase") return WorstCaseSummary(result);
  if (kind == "sizing") return SizingSummary(result);
  if (kind == "boundary") return BoundarySummary(result);
  return json::object();
}

}  // namespace tumbledock::app
