#include "study/feasibility_spec.h"

#include <sstream>

namespace tumbledock::study {

using feasibility::FeasibilitySpec;

feasibility::FeasibilitySpec ReadFeasibilitySpec(StudyReader& r, double duration) {
  FeasibilitySpec spec;  // its in-class defaults are the fallbacks below
  // Derived default: the simulation's time limit (later captures are never seen).
  spec.capture_time_max = r.Number("/feasibility/requirements/capture_time_max_s", duration,
                                   Bounds::Positive());
  if (spec.capture_time_max > duration * (1.0 + 1e-12)) {
    std::ostringstream m;
    m << "the capture-time requirement (" << spec.capture_time_max
      << " s) exceeds the simulation's time limit (" << duration
      << " s): a later capture would never be seen; raise /simulation/duration_s or lower it";
    r.AddIssue("/feasibility/requirements/capture_time_max_s", m.str());
  }
  spec.delta_v_max = r.OptionalNumber("/feasibility/requirements/delta_v_max_m_s", Bounds::Positive());
  spec.margin_required = r.Number("/feasibility/requirements/margin_required",
                                  spec.margin_required, Bounds{0.0, std::nullopt, 0.99});
  spec.parts.montecarlo = r.Boolean("/feasibility/parts/montecarlo", spec.parts.montecarlo);
  spec.parts.sensitivity = r.Boolean("/feasibility/parts/sensitivity", spec.parts.sensitivity);
  spec.parts.worstcase = r.Boolean("/feasibility/parts/worstcase", spec.parts.worstcase);
  spec.parts.boundary = r.Boolean("/feasibility/parts/boundary", spec.parts.boundary);
  spec.parts.sizing = r.Boolean("/feasibility/parts/sizing", spec.parts.sizing);
  if (!r.Has("/actuators/wheel_momentum_max_Nms") ||
      r.document().at(nlohmann::json::json_pointer("/actuators/wheel_momentum_max_Nms")).is_null()) {
    r.AddIssue("/actuators/wheel_momentum_max_Nms",
               "a feasibility study judges the wheels against their capacity: give H_max [N·m·s]");
  }
  if (spec.parts.montecarlo && !r.Has("/campaign")) {
    r.AddIssue("/campaign", "the Monte Carlo part needs the uncertainty as a campaign section "
                            "(cases, sampling, parameters), or set /feasibility/parts/montecarlo "
                            "to false");
  }
  if (!spec.parts.montecarlo && r.Has("/campaign")) {
    r.AddIssue("/feasibility/parts/montecarlo",
               "false, but a campaign section is given: remove one of them");
  }
  return spec;
}

}  // namespace tumbledock::study
