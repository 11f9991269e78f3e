#include "report/boundary_check_output.h"

#include "analysis/json_values.h"

namespace tumbledock::report {

// This file formats a boundary run: its types are read unqualified.
using namespace tumbledock::boundary;


using nlohmann::json;

json SpinEvaluationJson(const SpinEvaluation& e) {
  json j = {{"spin_deg_s", e.spin_deg_s},
            {"worst_peak_wheel_momentum", analysis::NumberOrNull(e.worst_peak)},
            {"saturated", e.saturated},
            {"simulations", e.simulations},
            {"worst_parameters", e.worst_parameters},
            {"stop_reason", e.stop_reason}};
  if (!e.saturated_by.empty()) j["saturated_by"] = e.saturated_by;
  return j;
}

json PointCheckJson(const BoundaryPoint& p) {
  json checks = json::array();
  for (const PointCheck& c : p.checks) {
    json o = SpinEvaluationJson(c.outcome);
    o["counterexample"] = c.counterexample;
    checks.push_back(o);
  }
  return {{"checks", checks},
          {"uncorrected_omega_crit_deg_s", p.uncorrected_roots},
          {"corrected", p.Corrected()},
          {"verified", p.Verified()}};
}

json IndependentCheckJson(const boundary::BoundaryJob& s, const BoundaryRun& run) {
  const boundary::BoundaryVerificationSpec& v = s.boundary.verification;
  return {{"definition",
           "each boundary point with a root is checked at inside_factor * omega_crit by a search "
           "that shares no starting point with the inner search (shifted Sobol sample under its "
           "own seed, the neighbouring points' worst points, BOBYQA polishes); a saturating member "
           "found there is a counterexample, and the root is searched again below it"},
          {"spin_factor", v.inside_factor},
          {"samples", v.independent_samples},
          {"polishes", v.independent_polishes},
          {"polish_evaluations", v.independent_polish_evaluations},
          {"max_corrections", v.max_corrections},
          {"points_checked", run.points_checked},
          {"points_passed_first_check", run.points_passed_first_check},
          {"pass_fraction", run.points_checked > 0
                                ? json(static_cast<double>(run.points_passed_first_check) /
                                       static_cast<double>(run.points_checked))
                                : json(nullptr)},
          {"points_corrected", run.points_corrected},
          {"points_unresolved", run.points_unresolved},
          {"simulations", run.check_simulations}};
}

}  // namespace tumbledock::report
