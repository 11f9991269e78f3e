#include "cli/feasibility_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "feasibility/requirements.h"
#include "report/html_report.h"
#include "report/report_writer.h"
#include "study/json_io.h"

namespace tumbledock::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The sections each part's kind reads besides the base simulation sections.
const std::vector<std::string>& ComposedSections() {
  static const std::vector<std::string> kSections = {"campaign", "search", "boundary"};
  return kSections;
}

struct Part {
  std::string name;
  std::string kind;
  std::string description;
  bool enabled = true;
  bool lift_limits = true;
  std::vector<std::string> sections;  ///< composed sections it keeps
};

std::vector<Part> Parts(const study::Study& s) {
  const study::FeasibilityParts& p = s.feasibility.parts;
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
       "NLopt worst-case search over the search section's uncertain set, limits lifted: the "
       "largest demanded wheel momentum found and the point that demands it.",
       p.worstcase, true, {"search"}},
      {"boundary", "boundary",
       "The critical debris spin at which the worst case first saturates H_max, over the boundary "
       "section's coordinates (H_max kept: the boundary is where it is reached).",
       p.boundary, false, {"search", "boundary"}},
      {"sizing", "sizing",
       "The smallest wheel (momentum and torque) whose worst case captures without saturating, "
       "with the search section's margin, verified by re-simulation with that wheel.",
       p.sizing, true, {"search"}},
  };
}

/// The section a part cannot run without ("" when it has all it needs).
std::string MissingSection(const study::Study& s, const Part& part) {
  for (const std::string& section : part.sections) {
    if (!s.resolved.contains(section)) return section;
  }
  return "";
}

json ReadReport(const std::string& dir) {
  return study::ReadJsonFile((fs::path(dir) / "report.json").string());
}

/// The demands of one run's metrics (simulation result or campaign record metrics).
void ObserveRun(const json& m, const std::string& label, bool box_envelope,
                std::vector<feasibility::Requirement>* table) {
  const auto number = [&](const char* key) {
    return m.contains(key) && m[key].is_number() ? m[key].get<double>()
                                                 : std::numeric_limits<double>::quiet_NaN();
  };
  (*table)[0].Observe(number(box_envelope ? "peak_wheel_momentum_per_wheel" : "peak_wheel_momentum"),
                      label);
  (*table)[1].Observe(number("peak_wheel_torque"), label);
  (*table)[2].Observe(number("peak_thrust"), label);
  if (m.value("captured", false)) {
    (*table)[3].Observe(number("capture_time_s"), label);
  } else {
    (*table)[3].ObserveUnbounded(label, "did not capture (" + m.value("status", std::string("?")) +
                                            ")");
  }
  (*table)[4].Observe(number("delta_v"), label);
}

std::vector<feasibility::Requirement> EmptyTable(const study::Study& s) {
  const dynamics::ActuatorLimits& limits = s.simulation.plant.limits;
  const bool box = limits.envelope == dynamics::WheelEnvelope::kBox;
  return {
      {"wheel_momentum", "N·m·s",
       std::string("peak demanded wheel momentum ") + (box ? "max_i |h_w,i| (box envelope)" : "|h_w| (ball envelope)") +
           " vs H_max", limits.wheel_momentum},
      {"wheel_torque", "N·m", "peak wheel torque max_i |τ_w,i| vs the per-wheel limit",
       limits.wheel_torque},
      {"thrust_per_axis", "N", "peak thrust max_i |F_C,i| vs the per-axis limit",
       limits.thrust_per_axis},
      {"capture_time", "s", "confirmed capture time vs the latest acceptable",
       s.feasibility.capture_time_max},
      {"delta_v", "m/s", "approach delta-v ∫|F|/m dt vs the budget", s.feasibility.delta_v_max},
  };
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

double NaN() { return std::numeric_limits<double>::quiet_NaN(); }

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
              {"evaluations", r["evaluations"]}};
}

json BoundarySummary(const json& r) {
  const json& b = r["boundary"];
  json out{{"points_with_root", b["points_with_root"]},
           {"censored_points", b["censored_points"]},
           {"physical_bound_deg_s", b["physical_bound_deg_s"]},
           {"fit_status", r["fit"].value("status", std::string(""))},
           {"verification_correct_fraction", r["verification"].value("correct_fraction", json())},
           {"simulations", r.value("simulations", json())}};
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

json PartStudyJson(const study::Study& s, const std::string& part, const std::string& kind,
                   bool lift_limits) {
  json doc = s.resolved;
  doc["kind"] = kind;
  doc["name"] = s.name + "-" + part;
  doc["description"] = "Part '" + part + "' of the feasibility study " + s.name + ".";
  doc.erase("feasibility");
  const std::vector<Part> parts = Parts(s);
  std::vector<std::string> keep;
  for (const Part& p : parts) if (p.name == part) keep = p.sections;
  for (const std::string& section : ComposedSections()) {
    if (std::find(keep.begin(), keep.end(), section) == keep.end()) doc.erase(section);
  }
  // Only the sizing part reads the sizing settings of the shared search section.
  if (kind != "sizing" && doc.contains("search")) doc["search"].erase("sizing");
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

int RunFeasibility(const study::Study& s, const std::string& dir, const RunOptions& options,
                   report::Provenance provenance) {
  const bool box = s.simulation.plant.limits.envelope == dynamics::WheelEnvelope::kBox;
  std::vector<feasibility::Requirement> table = EmptyTable(s);
  json parts = json::object();
  long simulations = 0;
  const std::vector<Part> list = Parts(s);
  int index = 0;
  for (const Part& part : list) {
    ++index;
    json entry{{"kind", part.kind}, {"directory", part.name}, {"description", part.description}};
    const std::string missing = MissingSection(s, part);
    if (!part.enabled || !missing.empty()) {
      entry["status"] = "skipped";
      entry["message"] = !part.enabled ? "disabled in /feasibility/parts"
                                       : "the study has no " + missing + " section";
      parts[part.name] = entry;
      continue;
    }
    const std::string part_dir = (fs::path(dir) / part.name).string();
    if (!options.quiet) {
      std::cerr << s.name << ": part " << index << "/" << list.size() << " " << part.name << " ("
                << part.kind << ")\n";
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      const study::Study sub =
          study::LoadStudyFromJson(PartStudyJson(s, part.name, part.kind, part.lift_limits), s.file);
      RunOptions o = options;
      o.out_dir = part_dir;
      o.resume = false;
      fs::remove(fs::path(part_dir) / "report.json");  // a stale one must not pass for this run's
      const int code = RunStudy(sub, s.file, part_dir, o);
      // A part may finish with a negative finding and exit 1 (sizing whose recommended wheel is
      // not verified): its report still holds the numbers. Without a report it failed.
      if (code != kExitSuccess && !fs::exists(fs::path(part_dir) / "report.json")) {
        throw std::runtime_error("exit code " + std::to_string(code) + " and no report.json");
      }
      if (code != kExitSuccess) {
        entry["message"] = "the part exited with " + std::to_string(code) +
                           " (a negative finding; see its report.json)";
        if (!fs::exists(fs::path(part_dir) / report::kHtmlReportFile)) {
          WriteHumanReport(part_dir, true);
        }
      }
      const json report = ReadReport(part_dir);
      const json& r = report["result"];
      entry["files"] = json::object();
      for (auto it = r["files"].begin(); it != r["files"].end(); ++it) entry["files"][it.key()] = it.value();
      if (part.kind == "simulation") {
        ObserveRun(r, part.name, box, &table);
        entry["summary"] = SimulationSummary(r);
        ++simulations;
      } else if (part.kind == "montecarlo") {
        std::ifstream in(fs::path(part_dir) / "cases.jsonl");
        std::string line;
        while (std::getline(in, line)) {
          const json record = json::parse(line);
          json metrics = record.value("metrics", json::object());
          metrics["status"] = record["status"];
          ObserveRun(metrics, part.name + " case " + record["index"].dump(), box, &table);
          ++simulations;
        }
        entry["summary"] = CampaignSummary(r);
      } else if (part.kind == "worstcase" || part.kind == "sizing") {
        // The worst point's demands (search/worst_case.h: envelope lifted; thrust and delta-v
        // are not part of a search point's outcome, the nominal and Monte Carlo parts give them).
        const json& w = r["worst"];
        const std::string label = part.name + " worst point";
        table[0].Observe(w.value("peak_demanded_wheel_momentum", NaN()), label);
        table[1].Observe(w.value("peak_wheel_torque", NaN()), label);
        if (w.value("captured", false)) {
          table[3].Observe(w["capture_time"].get<double>(), label);
        } else {
          table[3].ObserveUnbounded(label, "did not capture (" + w.value("status", std::string("?")) + ")");
        }
        entry["summary"] = part.kind == "worstcase" ? WorstCaseSummary(r) : SizingSummary(r);
        simulations += r.value("simulations", r.value("evaluations", 0L));
      } else if (part.kind == "boundary") {
        entry["summary"] = BoundarySummary(r);
        simulations += r.value("simulations", 0L);
      }
      entry["status"] = "ran";
    } catch (const std::exception& e) {
      // A part that fails is recorded; the requirements it would have fed stay unobserved
      // (not_evaluated → infeasible), so a failure never passes for a pass.
      entry["status"] = "failed";
      entry["message"] = e.what();
      std::cerr << s.name << ": part " << part.name << " failed: " << e.what() << "\n";
    }
    entry["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    parts[part.name] = entry;
  }

  const double m = s.feasibility.margin_required;
  feasibility::Assessment assessment = feasibility::Assess(table, m);
  if (parts.contains("sizing") && parts["sizing"]["status"] == "ran") {
    // What wheel would do: the answer an analyst wants next to a verdict on the wheels.
    const json& z = parts["sizing"]["summary"];
    std::ostringstream w;
    w << "; sizing recommends H_max = " << z["recommended_wheel_momentum_Nms"].get<double>()
      << " N·m·s and " << z["recommended_wheel_torque_Nm"].get<double>() << " N·m per wheel ("
      << (z["verified_with_recommended_wheel"].get<bool>() ? "no saturation" : "SATURATES")
      << " when the worst case is re-simulated with it"
      << (z["worst_case_captures"].get<bool>()
              ? ")"
              : "; that worst case does not capture within the time limit whatever the wheel)");
    assessment.reason += w.str();
  }
  json requirements = json::array();
  for (const feasibility::Requirement& r : table) requirements.push_back(r.ToJson(m));
  const json result{{"verdict", feasibility::ToString(assessment.verdict)},
                    {"verdict_reason", assessment.reason},
                    {"verdict_rules", feasibility::VerdictRules()},
                    {"margin_definition", feasibility::MarginDefinition()},
                    {"margin_required", m},
                    {"requirements", requirements},
                    {"parts", parts},
                    {"simulations", simulations},
                    {"units", {{"margin_required", "-"}, {"wall_time_s", "s"}}},
                    {"files", json::object()}};
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, "feasibility", s.resolved, provenance, result);
  if (!options.quiet) {
    std::cerr << s.name << ": verdict " << feasibility::ToString(assessment.verdict) << " ("
              << assessment.reason << ")\nwrote " << (fs::path(dir) / "report.json").string()
              << "\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::cli
