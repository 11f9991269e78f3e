#pragma once
/// Feasibility studies (kind "feasibility", issue 7): one debris description, the chaser's
/// hardware (the `actuators` section: H_max, wheel torque, thrust per axis) and the mission's
/// requirements, composed of parts that each run another study kind on the same sections:
///
///   nominal     kind simulation on the base sections, actuator limits lifted (demands measured)
///   montecarlo  kind montecarlo with the `campaign` section (the uncertainty), limits lifted
///   worstcase   kind worstcase with the `search` section (NLopt, envelope lifted)
///   sensitivity kind sensitivity over the campaign's distributions, limits lifted: the Sobol'
///               indices of the demand and the capture time (the drivers; its runs are counted,
///               not evidence: they keep only the indices' outputs)
///   boundary    kind boundary with the `boundary` and `search` sections (H_max kept)
///   sizing      kind sizing with the `search` section
///
/// Why the limits are lifted for the demands: a limited run and the same run without limits are
/// identical until the first contact with a limit, so a demand below its limit (margin ≥ 0) in
/// the lifted run means the limited run never touches the limit; a demand above it means the
/// limited run saturates (search/worst_case.h uses the same equivalence for the envelope).
///
///   "feasibility": {
///     "requirements": {"capture_time_max_s": T, "delta_v_max_m_s": dv, "margin_required": m},
///     "parts": {"montecarlo": true, "sensitivity": true, "worstcase": true, "boundary": true,
///               "sizing": true}
///   }
///   "sensitivity": {...}   optional: the sensitivity part's settings (study/probabilistic_spec.h;
///                          default kFeasibilitySensitivitySamples base samples)
/// The requirement table and verdict rules are in feasibility/requirements.h.
#include <optional>

namespace tumbledock::feasibility {

/// The sensitivity part's base samples N when the study gives no sensitivity section: N(D + 2)
/// runs for D uncertain coordinates (576 for the default study's 7), enough to rank the drivers
/// (bootstrap intervals ≈ ±0.15 at this N), not to resolve small indices.
inline constexpr long kFeasibilitySensitivitySamples = 64;

struct FeasibilityParts {
  bool montecarlo = true;
  bool sensitivity = true;
  bool worstcase = true;
  bool boundary = true;
  bool sizing = true;
};

struct FeasibilitySpec {
  double capture_time_max = 600.0;      ///< [s]; default: the simulation's duration
  std::optional<double> delta_v_max;    ///< [m/s]; none: reported, not judged
  double margin_required = 0.1;         ///< [-], in [0, 1)
  FeasibilityParts parts;
};

}  // namespace tumbledock::feasibility
