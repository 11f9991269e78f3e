#include "cli/feasibility_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

#include "core/error.h"
#include "feasibility/requirements.h"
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
  };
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
    if (!part.enabled) {
      entry["status"] = "skipped";
      entry["message"] = "disabled in /feasibility/parts";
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
      const int code = RunStudy(sub, s.file, part_dir, o);
      if (code != kExitSuccess) throw std::runtime_error("exit code " + std::to_string(code));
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
  const feasibility::Assessment assessment = feasibility::Assess(table, m);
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
