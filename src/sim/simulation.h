#pragma once
/// The closed-loop runner: a plant, a control law held over each control period (zero-order
/// hold), fixed-step RK4 integration, capture / saturation / timeout / divergence events and
/// the run's metrics (MODEL.md names).
///
/// Time line: at t_k = k·T_c the law computes a command from the plant state; thrust is then
/// body-fixed (F_C held constant in C, as real thrusters fire), limits are applied, and the plant
/// is integrated over [t_k, t_k + T_c] in `integration_substeps` RK4 steps. The wheel momentum is
/// projected back onto its envelope after each step (RK4 overshoot of a saturated wheel), so it
/// never exceeds H_max.
///
/// Samples and steps. The state is sampled at every RK4 step end (t_k + j·h, j = 1…substeps)
/// and at t = 0; the command held over [t_k, t_k + T_c] is "the step ending at t_k + T_c". The
/// capture tolerances are checked at the control instants t_k. Metrics "over [0, t]" take the
/// state samples at times ≤ t and the steps ending at or before t.
///
/// Capture and what the approach metrics cover (MODEL.md: peaks cover the run until capture).
/// Capture is confirmed at t_c + dwell when every tolerance held at each control instant of
/// [t_c, t_c + dwell]; `capture_time` is t_c, the start of that dwell. The approach metrics
/// (peak momentum, per wheel and per axis, peak wheel torque, peak thrust, delta-v, saturation
/// and threshold events) of a run that captures are those of [0, capture_time]: the dwell only
/// confirms a capture already made, and what the chaser spends in it (the ≈ 6.5 N that holds the
/// grip point, the misalignment torque that keeps loading the wheels) is holding, not
/// approaching. Saturation and the threshold follow the peak, so `saturated` ⇔ the reported peak
/// reached the envelope, whether or not the hold would saturate later. Implementation: the running
/// metrics are copied at the control instant where the tolerances start holding, and that copy is
/// reported if the dwell completes; a dwell that breaks discards it. A run that does not capture
/// reports its metrics over [0, end_time]. With `stop_at_capture` false the run goes on after the
/// capture is confirmed and these metrics stay those of [0, capture_time]; the hold's largest
/// momentum (the dwell and after) is `post_capture_peak_wheel_momentum`, the rest is in the
/// trajectory.
#include <functional>
#include <optional>
#include <string>

#include "control/sdre_controller.h"
#include "core/constants.h"
#include "dynamics/plant.h"
#include "sim/run_diagnosis.h"

namespace tumbledock::sim {

/// Capture means every tolerance held continuously for `dwell` (MODEL.md defaults).
struct CaptureTolerances {
  double distance = 0.01;            ///< grip-point distance [m]
  double speed = 0.005;              ///< grip-point relative speed [m/s]
  double attitude = 0.5 * kDegToRad; ///< attitude error [rad]
  double rate = 0.05 * kDegToRad;    ///< relative rate [rad/s]
  double dwell = 5.0;                ///< [s]
};

struct SimulationSettings {
  double duration = 600.0;          ///< time limit [s]
  double control_period = 0.1;      ///< T_c [s] (10 Hz)
  int integration_substeps = 1;     ///< RK4 steps per control period
  double output_step = 1.0;         ///< trajectory sample spacing [s] (a multiple of T_c)
  bool stop_at_capture = true;      ///< end the run when capture is confirmed
  CaptureTolerances capture;
  /// A run whose grip distance exceeds this has diverged [m].
  double divergence_distance = 1.0e5;
  /// Early stop: the run ends (status kStoppedAboveWheelMomentum, never captured, end_time = the
  /// crossing) at the first integration step of the approach whose wheel momentum exceeds this
  /// [N·m·s] — a search that only needs "does it saturate?" cuts saturating runs short. Measured
  /// like the envelope: |h_w| (ball), max_i |h_w,i| (box). Like the peaks it concerns the
  /// approach [0, capture_time]: a crossing inside a dwell in progress is pending — if the dwell
  /// completes the run captured below the limit and goes on as if nothing had crossed; if the
  /// tolerances break first (or the time limit comes) the run stops then, reporting the metrics as
  /// they were at the crossing. So a stopped run and the same run without the stop agree on
  /// "approach peak above the limit". Crossings after capture are ignored.
  std::optional<double> stop_above_wheel_momentum;
  /// Records the first time in the approach the wheel momentum (same measure) exceeds this
  /// [N·m·s]: with the envelope lifted and this set to H_max, it is the saturation time of the
  /// limited run. A crossing after capture_time is not recorded (see the file comment).
  std::optional<double> wheel_momentum_threshold;
};

enum class RunStatus { kOk, kNotCaptured, kRiccatiFailure, kDiverged, kStoppedAboveWheelMomentum };
const char* ToString(RunStatus status);

/// A control law: the command for the plant state at t_k (before actuator limits), with the
/// Riccati diagnostics when the law solves one. `previous` is the step this law returned at
/// t_{k−1} in the same run, nullptr at the first step; an SDRE law warm-starts its Riccati solve
/// from its P and reuses its gain when the solve fails (control::SdreController::Compute).
/// A law must be a pure function of its arguments (the Model/Data split of Pinocchio): the
/// per-run memory is the runner's, not the law's, so one law — or any copy — may serve
/// consecutive runs and concurrent threads, and every run starts cold whatever ran before, which
/// is what makes a case replay and a rerun exact.
using ControlLaw = std::function<control::ControlStep(
    double t, const dynamics::PlantState& state, const control::ControlStep* previous)>;

/// One sample of the trajectory (MODEL.md trajectory columns).
struct TrajectorySample {
  double t = 0.0;
  dynamics::PlantState state;
  Vector4d q_CD = Vector4d(0, 0, 0, 1);
  Vector3d w_CD_D = Vector3d::Zero();
  dynamics::DockingPoints points;
  dynamics::ActuatorCommand command;  ///< as applied (after limits), τ_w_C and F_C
};
using TrajectoryObserver = std::function<void(const TrajectorySample&)>;

struct RunMetrics {
  RunStatus status = RunStatus::kNotCaptured;
  std::string message;
  bool captured = false;
  double capture_time = 0.0;        ///< start of the dwell that confirmed capture [s]
  double end_time = 0.0;            ///< [s]
  // Approach metrics: over [0, capture_time] when captured, else over [0, end_time] (file comment).
  double peak_wheel_momentum = 0.0;            ///< max |h_w| [N·m·s]
  double peak_wheel_momentum_per_wheel = 0.0;  ///< max_i |h_w,i| [N·m·s]
  Vector3d peak_wheel_momentum_axes = Vector3d::Zero();  ///< max |h_w,i| per wheel [N·m·s]
  bool saturated = false;           ///< the wheel momentum reached the envelope
  double saturation_time = 0.0;     ///< first time on the envelope [s]
  bool threshold_exceeded = false;  ///< settings.wheel_momentum_threshold was exceeded
  double threshold_time = 0.0;      ///< the first step end above it [s]
  double delta_v = 0.0;             ///< ∫|F|/m dt [m/s]
  double peak_wheel_torque = 0.0;   ///< max_i |τ_w,i| applied [N·m]
  double peak_thrust = 0.0;         ///< max_i |F_C,i| applied [N]
  /// max |h_w| over the samples after capture_time until end_time: the confirmation dwell, and
  /// the hold when stop_at_capture is false. 0 when not captured [N·m·s].
  double post_capture_peak_wheel_momentum = 0.0;
  double final_distance = 0.0;      ///< [m]
  double final_speed = 0.0;         ///< [m/s]
  double final_attitude_error = 0.0;  ///< [rad]
  double final_rate_error = 0.0;    ///< [rad/s]
  Vector3d final_wheel_momentum_C = Vector3d::Zero();  ///< [N·m·s]
  int control_steps = 0;
  int riccati_failures = 0;
  int riccati_fallbacks = 0;
  /// Steps whose warm start (from the previous step's P) did not converge, so the solve started
  /// cold: costs time, not accuracy (docs/sdre.md, "Warm start").
  int riccati_warm_start_rejections = 0;
  double max_riccati_residual = 0.0;
  /// Why the run did not capture (reason kNone when it did): limit activity over the approach,
  /// the errors' final values and trends, the demanded peaks (sim/run_diagnosis.h).
  NonCaptureDiagnosis diagnosis;
};

/// Runs one simulation from `initial` (t = 0). `law` may be empty (no control). The run owns
/// its controller memory: the previous step, passed to `law` at the next control instant.
/// Reentrant: concurrent calls share nothing but their (const) arguments.
RunMetrics Simulate(const dynamics::Plant& plant, const dynamics::PlantState& initial,
                    const ControlLaw& law, const SimulationSettings& settings,
                    const TrajectoryObserver& observer = {});

/// Relative attitude and rate of C w.r.t. D (q_CD with q4 ≥ 0, w_CD_D = R_DC·w_CI_C − w_DI_D).
void RelativeAttitude(const dynamics::PlantState& state, Vector4d* q_CD, Vector3d* w_CD_D);

}  // namespace tumbledock::sim
