#pragma once
/// Worst-case search over an uncertain set (issue 5) — ALSO THE API FOR THE BOUNDARY STUDY
/// (issue 6): FindWorstCase with the spin magnitude fixed (UncertainSet::Fix) and the other
/// coordinates searched or fixed gives the worst case at that spin; `stop_at_first_saturation`
/// and `stop_above_wheel_momentum` cut the search and the runs short once saturation is known.
///
/// Objective: the peak demanded wheel momentum of the closed-loop docking, evaluated with the
/// momentum envelope LIFTED (wheel torque and thrust limits kept). Equivalence used: a run with
/// envelope H_max saturates iff the same run without the envelope exceeds H_max, since both
/// trajectories are identical until the first contact with the envelope; the saturation time is
/// the lifted run's first crossing of H_max (tests/search/worst_case_test.cpp checks it). So one
/// simulation per evaluation gives both `peak_demanded_wheel_momentum` (which keeps growing past
/// H_max, so saturation cannot hide the worst case) and `saturated`. The envelope measure is
/// |h_w| for the ball envelope and max_i |h_w,i| for the box (MODEL.md).
///
/// Coordinates x (the search box), in the order of the set's parameters:
///   scalar      1 coordinate in [lower, upper] (the parameter's unit)
///   vector      3 coordinates in their per-component boxes
///   direction   3 coordinates v ∈ [−1, 1]³, direction = v/|v|. Why: any 2-angle chart of the
///               sphere has poles where one angle degenerates (the objective is flat along it
///               and local optimisers stall, DIRECT's boxes pile up); v/|v| is smooth with a
///               full-rank Jacobian onto the tangent plane at every direction — no point of the
///               sphere is special. The price is one flat (radial) coordinate, which DIRECT and
///               BOBYQA tolerate. |v| < 1e-9 (the cube's centre, DIRECT's first sample) maps to
///               the base spec's direction.
/// Runaway demand: some points of wide sets make the closed loop run away (the demanded momentum
/// grows without bound, 1e40 N·m·s and beyond, until the state overflows). Such a value says
/// nothing beyond "far above any wheel", and it would swamp the search. So every run stops once
/// the demand exceeds the runaway cap (runaway_factor × H_max, or runaway_wheel_momentum), is
/// recorded as `runaway` with peak demand = the cap. A flat cap would make every runaway point
/// equally bad (measured: half of the paper's spherical set runs away, and the search then only
/// ties with random sampling), so a runaway point scores cap·(2 − t_cap/T) (RunawayObjective):
/// continuous with the non-runaway values (≤ cap) at t_cap = T, and the sooner the closed loop
/// runs away, the worse — the worst case is the fastest runaway.
/// Failure policy: a run that ends in a Riccati failure or divergence is recorded with its
/// status and scores its peak |h_w| reached before the failure when finite, else 0 (documented
/// value kFailedRunObjective); the search continues.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "search/optimiser.h"
#include "search/search_settings.h"
#include "scenario/simulation_spec.h"

namespace tumbledock::search {


/// Objective of a run whose state became non-finite [N·m·s].
inline constexpr double kFailedRunObjective = 0.0;

struct WorstCaseSettings {
  OptimiserSettings optimiser;  ///< algorithm, local_algorithm, max_evaluations, tolerances ...
  /// Each evaluation stops its run once |h_w| exceeds this [N·m·s] (the value then is only a
  /// lower bound of the demand); none = run to capture or the time limit.
  std::optional<double> stop_above_wheel_momentum;
  /// Runaway cap [N·m·s]: given, or runaway_factor × H_max (none without H_max).
  std::optional<double> runaway_wheel_momentum;
  double runaway_factor = 10.0;  ///< [-]
  /// End the search at the first saturating evaluation (stop_reason says so).
  bool stop_at_first_saturation = false;
  /// The controller believes the true misalignment of each point (campaign_spec.h default).
  bool assumed_misalignment_follows_true = true;
  /// Points x to evaluate first and polish from (a previous worst point: warm start).
  std::vector<std::vector<double>> warm_starts;
  /// Optional: the run's restart journal (search/evaluation_cache.h). One cache serves one base
  /// spec: its keys name the set and the settings above, not the base.
  EvaluationCache* cache = nullptr;
};

/// One evaluated point's physics (also the `detail` of its history record).
struct PointOutcome {
  nlohmann::json parameters;           ///< {name: value} as applied (directions unit)
  std::string status;                  ///< sim::RunStatus name
  std::string message;
  double peak_demanded_wheel_momentum = 0.0;  ///< envelope measure, envelope lifted [N·m·s]
  std::optional<double> wheel_momentum_limit; ///< H_max of the point [N·m·s]
  bool saturated = false;              ///< demanded peak > H_max
  bool runaway = false;                ///< stopped at the runaway cap (demand ≥ cap)
  double saturation_time = 0.0;        ///< first crossing of H_max [s] (when saturated)
  bool captured = false;
  double capture_time = 0.0;           ///< [s]
  double peak_wheel_torque = 0.0;      ///< max_i |τ_w,i| applied [N·m]
  double end_time = 0.0;               ///< [s]
  /// Why the run did not capture (sim/run_diagnosis.h reason name; "none" when it captured;
  /// "" when read from an evaluation written before the diagnosis existed).
  std::string diagnosis_reason;
  nlohmann::json ToJson() const;
  /// The outcome ToJson wrote (an evaluation's `detail`).
  static PointOutcome FromJson(const nlohmann::json& j);
};

struct WorstCaseResult {
  std::vector<double> x;               ///< the worst point's coordinates
  nlohmann::json parameters;           ///< the worst point as named parameter values
  double peak_demanded_wheel_momentum = 0.0;  ///< [N·m·s]
  bool saturated = false;
  PointOutcome worst;                  ///< the worst point's full outcome
  long evaluations = 0;                ///< simulations of the search (random excluded)
  std::string stop_reason;
  OptimiseResult search;               ///< history, random comparison, wall time
  std::optional<PointOutcome> random_worst;  ///< the random sample's largest (if run)
};

/// Reports each finished evaluation (from any thread, serialised).
using Progress = EvaluationObserver;

/// The search box of the set's searched coordinates; throws std::invalid_argument for an empty
/// set (nothing searched) or lower > upper.
Box SearchBox(const UncertainSet& set);
/// The named parameter values of coordinates x (searched and fixed parameters).
nlohmann::json ParametersAt(const UncertainSet& set, const std::vector<double>& x);
/// `base` with the parameters of x applied (scenario::ApplyCaseParameters).
scenario::SimulationSpec SpecAt(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const std::vector<double>& x, bool assumed_misalignment_follows_true);
/// One simulation of x with the envelope lifted (see above).
PointOutcome EvaluatePoint(const scenario::SimulationSpec& base, const UncertainSet& set,
                           const std::vector<double>& x, const WorstCaseSettings& settings);

/// Maximises the peak demanded wheel momentum over `set`. Deterministic for (inputs, seed) and
/// any thread count.
WorstCaseResult FindWorstCase(const scenario::SimulationSpec& base, const UncertainSet& set,
                              const WorstCaseSettings& settings, std::uint64_t seed, int threads,
                              const Progress& progress = {});

/// The most simulations FindWorstCase makes (search/optimiser.h EvaluationCeiling, with the
/// settings' warm starts plus `more_warm_starts` and the set's principal-spin projections).
long WorstCaseCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                      const WorstCaseSettings& settings, long more_warm_starts = 0);

/// Objective of a runaway point: cap·(1 + (1 − t_cap/T)) for the time t_cap it reached the cap
/// in a run of duration T [N·m·s] (see above).
double RunawayObjective(double cap, double time_at_cap, double duration);

/// The physical lower bound of the worst case (MODEL.md): a chaser that ends rotating with the
/// debris holds |h_w| ≈ |I_C·w_DI|; over all spin directions its largest value is
/// λ_max(I_C)·|w_DI| [N·m·s] for spin magnitude `spin` [rad/s].
double PhysicalLowerBound(const Matrix3d& I_C, double spin);

}  // namespace tumbledock::search
