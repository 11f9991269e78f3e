#include "study/feasibility_parts.h"

#include <algorithm>

#include "core/diagonal_values.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

/// The sections each part's kind reads besides the base simulation sections.
const std::vector<std::string>& ComposedSections() {
  static const std::vector<std::string> kSections = {"campaign", "search", "boundary",
                                                      "sensitivity"};
  return kSections;
}

}  // namespace

std::vector<FeasibilityPart> FeasibilityParts(const Study& s) {
  const feasibility::FeasibilityParts& p = s.feasibility.parts;
  return {
      {"nominal", "simulation",
       "The nominal docking of the debris as described, the wheel momentum envelope lifted (and "
       "the torque and thrust limits when the actuators clip the command): the demands of the "
       "nominal case.",
       true, true, {}},
      {"montecarlo", "montecarlo",
       "Monte Carlo over the uncertainty (the campaign section), limits lifted as for the "
       "nominal docking: the spread of the demands and the cases that set them.",
       p.montecarlo, true, {"campaign"}},
      {"sensitivity", "sensitivity",
       "Sobol' first-order and total indices of the peak demanded wheel momentum and the capture "
       "time over the campaign's distributions (limits lifted, OpenTURNS pick-freeze design with "
       "bootstrap intervals): which uncertain inputs drive the demand. Its runs are counted, not "
       "evidence.",
       p.sensitivity, true, {"campaign", "sensitivity"}},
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

std::string MissingSection(const Study& s, const FeasibilityPart& part) {
  for (const std::string& section : part.sections) {
    if (section == "sensitivity") continue;  // optional: PartStudyJson supplies the defaults
    if (!s.resolved.contains(section)) return section;
  }
  return "";
}

json PartStudyJson(const Study& s, const std::string& part, const std::string& kind,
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
  // The sensitivity part draws its own samples from the campaign's distributions.
  if (kind == "sensitivity") {
    doc["campaign"].erase("cases");
    doc["campaign"].erase("sampling");
    if (!doc.contains("sensitivity")) {
      doc["sensitivity"] = {{"base_samples", feasibility::kFeasibilitySensitivitySamples}};
    }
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
  const scenario::ControlSpec& control = s.simulation.control;
  if (control.auto_weights) {
    // The weights were designed for the study's scenario, limits included: every part runs with
    // them, not with weights re-derived for its own (lifted) limits.
    json& sdre = doc["control"]["sdre"];
    sdre.erase("weights");
    sdre["Q_diagonal"] = DiagonalValues(control.sdre.Q);
    sdre["R_diagonal"] = DiagonalValues(control.sdre.R);
  }
  if (lift_limits) {
    doc["actuators"]["wheel_momentum_max_Nms"] = nullptr;
    // The JSON form of scenario::WithLimitsLifted, by the same rule.
    if (!scenario::ControllerScalesIntoLimits(control)) {
      doc["actuators"]["wheel_torque_max_Nm"] = nullptr;
      doc["actuators"]["thrust_max_N"] = nullptr;
    }
  }
  return doc;
}

}  // namespace tumbledock::study
