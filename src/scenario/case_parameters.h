#pragma once
/// The one catalogue of case parameters: what a campaign may vary, a search may search, a
/// boundary may span. Each has a name (its unit in it), a shape, a legal range and the way it is
/// applied to a copy of the base simulation. A parameter is added here and nowhere else: the
/// study reader, the searches, the boundary and the tests take their lists from this table.
///
///   debris_spin_deg_s        |w_DI_D| [deg/s] (direction kept, or debris_spin_direction)
///   debris_spin_direction    direction of w_DI_D in D (unit)
///   inertia_ratio            k: I_D = diag(k·Izz, k·Izz, Izz), Izz = the base I_D(z, z) [-]
///   misalignment_mm          |d_C| [mm] (direction kept, or misalignment_direction)
///   misalignment_direction   direction of d_C in C (unit)
///   attitude_bandwidth_scale, translation_bandwidth_scale
///                            the loops' bandwidths × s at unchanged damping
///                            (control::ScaleBandwidths), on the base weights [-]
///   R_wheel, R_thrust        R̃ and R_F of R = diag(R̃·I3, R_F·I3) [-]
///   wheel_momentum_max_Nms   H_max [N·m·s]
///   initial_position_offset_m, initial_velocity_offset_m_s
///                            added to the base r_CD_O [m] / v_CD_O [m/s] in O (3 components)
///   divergence_distance_m    the run's divergence distance [m] (a robustness/test knob)
/// Unless told otherwise (`assumed_misalignment_follows_true`), the controller believes in each
/// case's true misalignment (MODEL.md's default).
#include <optional>
#include <string>
#include <vector>

#include "scenario/simulation_spec.h"

namespace tumbledock::scenario {

enum class ParameterShape { kScalar, kDirection, kVector };

/// The legal values of a scalar parameter (unset bounds are not checked).
struct ParameterRange {
  std::optional<double> min;            ///< value ≥ min
  std::optional<double> exclusive_min;  ///< value > exclusive_min
  /// value ≤ max: far beyond any mission, so that a sampled or searched range stays one the
  /// simulation and NLopt can work in (a spin range to 1e308 deg/s hung COBYLA inside NLopt).
  std::optional<double> max;
};

struct CaseParameterInfo {
  const char* name;          ///< the unit is in the name (deg_s, mm, m, m_s, Nms)
  ParameterShape shape;
  ParameterRange range;      ///< scalars only
  bool boundary_coordinate;  ///< a boundary may span it (scalar, not the spin magnitude)
  const char* meaning;       ///< one line for the docs and error messages
};

/// Every case parameter, in the order of the table above.
const std::vector<CaseParameterInfo>& CaseParameterCatalogue();
/// nullptr when `name` is not a case parameter.
const CaseParameterInfo* FindCaseParameter(const std::string& name);
/// "a, b, c" of every name (for error messages).
std::string CaseParameterList();
/// The names of every case parameter, in catalogue order.
const std::vector<std::string>& CaseParameterNames();
/// Number of values a parameter of this shape has (1 or 3).
int ValueSize(ParameterShape shape);

/// A parameter's value in one case.
struct NamedValue {
  std::string name;
  std::vector<double> value;
};

struct CaseParameters {
  long index = 0;
  std::vector<NamedValue> values;  ///< in the design's parameter (or axis) order
  /// The value of `name`, or nullptr when the case does not vary it.
  const std::vector<double>* Find(const std::string& name) const;
};

/// What running a case gives: the run's metrics and the wheel envelope it ran with.
struct CaseOutcome {
  sim::RunMetrics metrics;
  std::optional<double> wheel_momentum_limit;  ///< H_max of the case [N·m·s]; none: unlimited
};

/// The base spec with the case's parameter values applied. Throws std::invalid_argument for a
/// value the model cannot take (e.g. a normal draw of k below 0.5); the engine records it.
SimulationSpec ApplyCaseParameters(const SimulationSpec& base, const CaseParameters& parameters,
                                   bool assumed_misalignment_follows_true);

/// Runs one simulation of `spec` without an observer (no trajectory kept).
CaseOutcome RunCase(const SimulationSpec& spec);

/// ApplyCaseParameters then RunCase: one case of a campaign. Reentrant (copies `base`).
CaseOutcome RunCaseAt(const SimulationSpec& base, const CaseParameters& parameters,
                      bool assumed_misalignment_follows_true);

}  // namespace tumbledock::scenario
