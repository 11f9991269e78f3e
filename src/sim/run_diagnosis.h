#pragma once
/// Why a run did not capture (issue 14, item 4): which actuator limit was active for what
/// fraction of the approach, which error did not converge, and one primary reason.
///
/// What is measured (by sim::Simulate, over the approach: [0, capture_time] when captured, else
/// [0, end_time], like the peaks of RunMetrics; N = the control steps held in it):
///   wheel_torque_fraction     steps on which some wheel torque was at its per-wheel limit: the
///                             runner's ApplyCommandLimits clipped |τ_w,i|, or the law reported
///                             it scaled τ_w_C into the limit (ControlStep::wheel_torque_limited);
///   thrust_fraction           the same for F_C per axis (ControlStep::thrust_limited);
///   wheel_momentum_fraction   steps during which h_w was on the momentum envelope at some RK4
///                             step end (the plant's envelope clamp, ClampToEnvelope: the
///                             outward wheel torque is lost there, EffectiveWheelTorque);
///   peak_demanded_*           max over the steps and axes of max(|demanded_i|, |command_i|), the
///                             law's command before any limit (ControlStep::demanded_command; a
///                             law that sets no demand leaves it zero, so the command counts)
///                             [N·m, N], beside the applied peaks of RunMetrics;
///   errors                    grip distance [m], grip speed [m/s], attitude error [rad],
///                             relative rate [rad/s] at the last control instant against the
///                             capture tolerance, and the trend: the max over the last ≈ 10 % of
///                             the run's control instants against the max over the ≈ 10 % before
///                             (ErrorTrend). Fixed memory: block maxima that merge pairwise as the
///                             run grows (TailMaxima), so both windows are 10–14 % of the run.
///
/// Primary reason (precedence, first that applies):
///   1. captured                                  → kNone
///   2. status diverged / riccati_failure / stopped_above_wheel_momentum → that status
///      (the outcome ends the run; a dominant limit is still named in the message)
///   3. no control law                            → kUncontrolled (capture not attempted)
///   4. a limit active on ≥ kDominantLimitFraction of the approach's steps: the one with the
///      largest fraction (ties: wheel momentum, then wheel torque, then thrust)
///                                                → kWheelMomentumSaturated / kWheelTorqueLimit /
///                                                  kThrustLimit
///   5. every error above its tolerance is shrinking → kTimeLimitConverging (more time would do)
///   6. otherwise                                 → kNotConverging (stalled, no limit dominant)
/// `message` is one sentence: the reason, the dominant limit with its fraction and demanded vs
/// available value, and each error that did not converge with its final value, tolerance and
/// trend. Units of the fields: SI; fractions in [0, 1].
#include <array>
#include <optional>
#include <string>

#include "control/sdre_controller.h"
#include "dynamics/actuators.h"

namespace tumbledock::sim {

/// A limit is the reason only when active on at least this fraction of the approach: a few
/// clipped steps in the first transient (the initial rate error, the first braking burn) slow a
/// capture by seconds, not explain a miss.
inline constexpr double kDominantLimitFraction = 0.05;
/// An error is shrinking when its max over the last window is below this times its max over the
/// window before: a converging loop with the nominal ≈ 35 s time constant shrinks by far more
/// per window (0.18 over 60 s); a stalled error (standing offset, limit cycle) stays near 1.
inline constexpr double kShrinkingRatio = 0.9;

enum class NonCaptureReason {
  kNone,                       ///< captured
  kUncontrolled,               ///< no control law: capture not attempted
  kDiverged,
  kRiccatiFailure,
  kStoppedAboveWheelMomentum,  ///< the early stop (SimulationSettings::stop_above_wheel_momentum)
  kWheelMomentumSaturated,
  kWheelTorqueLimit,
  kThrustLimit,
  kTimeLimitConverging,        ///< errors still shrinking at the time limit, no limit dominant
  kNotConverging,              ///< some error stalled, no limit dominant
};
/// Stable names: none, uncontrolled, diverged, riccati_failure, stopped_above_wheel_momentum,
/// wheel_momentum_saturated, wheel_torque_limit, thrust_limit, time_limit_converging,
/// not_converging.
const char* ToString(NonCaptureReason reason);
/// For reports: "wheel torque limit", "time limit (errors still shrinking)", ...
const char* Describe(NonCaptureReason reason);

enum class ErrorTrend {
  kUnknown,       ///< fewer than 4 control instants
  kShrinking,     ///< last-window max < kShrinkingRatio · previous-window max
  kNotShrinking,
};
const char* ToString(ErrorTrend trend);  ///< unknown, shrinking, not_shrinking

struct ErrorDiagnosis {
  double final_value = 0.0;    ///< at the last control instant [SI]
  double tolerance = 0.0;      ///< the capture tolerance [SI]
  double last_window_max = 0.0;      ///< max over the last ≈ 10 % of the run [SI]
  double previous_window_max = 0.0;  ///< max over the ≈ 10 % before [SI]
  ErrorTrend trend = ErrorTrend::kUnknown;
  bool Converged() const { return final_value <= tolerance; }
};

struct NonCaptureDiagnosis {
  NonCaptureReason reason = NonCaptureReason::kNone;
  std::string message;  ///< "" when captured
  long steps = 0;       ///< control steps of the approach (the fractions' denominator)
  double wheel_torque_fraction = 0.0;
  double thrust_fraction = 0.0;
  double wheel_momentum_fraction = 0.0;
  double peak_demanded_wheel_torque = 0.0;  ///< max_i |τ_w,i| demanded [N·m]
  double peak_demanded_thrust = 0.0;        ///< max_i |F_C,i| demanded [N]
  std::optional<double> wheel_torque_limit;    ///< available per wheel [N·m]
  std::optional<double> thrust_limit;          ///< available per axis [N]
  std::optional<double> wheel_momentum_limit;  ///< H_max [N·m·s]
  ErrorDiagnosis distance, speed, attitude, rate;
};

/// The per-step counters of the diagnosis, part of the runner's approach metrics (copied with
/// them when a dwell starts). Plain data, no allocation.
struct LimitActivity {
  long steps = 0;
  long wheel_torque_steps = 0;
  long thrust_steps = 0;
  long wheel_momentum_steps = 0;
  double peak_demanded_wheel_torque = 0.0;  ///< [N·m]
  double peak_demanded_thrust = 0.0;        ///< [N]

  /// One control step: the law's step (its demand and limit flags) and the command the runner
  /// applied after ApplyCommandLimits.
  void ObserveStep(const control::ControlStep& step, const dynamics::ActuatorCommand& applied);
};

/// Max of each of four errors over the run's control instants in fixed memory: kBlocks block
/// maxima; when all are full, neighbours merge and the block length doubles. Allocation-free.
class TailMaxima {
 public:
  static constexpr int kBlocks = 64;
  void Add(const std::array<double, 4>& errors);
  /// Max over the last ≈ 10 % of the samples and over the ≈ 10 % before (each window whole
  /// blocks, ≥ 10 % of the samples and < 10 % + one block, one block ≤ 1/32 of the run once it
  /// has more than kBlocks samples); false with fewer than 4 samples.
  bool Windows(std::array<double, 4>* last, std::array<double, 4>* previous) const;

 private:
  std::array<std::array<double, 4>, kBlocks> max_{};
  int blocks_ = 0;       // blocks in use
  long length_ = 1;      // samples per full block
  long in_last_ = 0;     // samples in the last block
};

/// How the runner ended the run (its RunStatus, before the diagnosis).
enum class RunEnd { kCaptured, kTimeLimit, kDiverged, kRiccatiFailure, kStoppedAboveWheelMomentum,
                    kUncontrolled };

/// The diagnosis of a finished run (see the file comment for the rules). `final_errors` and
/// `tolerances` in the order distance [m], speed [m/s], attitude [rad], rate [rad/s].
NonCaptureDiagnosis Diagnose(RunEnd end, double end_time, const LimitActivity& activity,
                             const TailMaxima& errors, const std::array<double, 4>& final_errors,
                             const std::array<double, 4>& tolerances,
                             const dynamics::ActuatorLimits& limits);

}  // namespace tumbledock::sim
