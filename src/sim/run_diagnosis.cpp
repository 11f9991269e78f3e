#include "sim/run_diagnosis.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/format.h"

namespace tumbledock::sim {
namespace {

double MaxAbs(const Vector3d& a, const Vector3d& b) {
  return std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
}

struct ErrorName {
  const char* name;
  const char* unit;
  double scale;  // SI → the unit shown
};
constexpr std::array<ErrorName, 4> kErrorNames{{{"grip distance", "m", 1.0},
                                                {"grip speed", "m/s", 1.0},
                                                {"attitude error", "deg", kRadToDeg},
                                                {"relative rate", "deg/s", kRadToDeg}}};

}  // namespace

const char* ToString(NonCaptureReason reason) {
  switch (reason) {
    case NonCaptureReason::kNone: return "none";
    case NonCaptureReason::kUncontrolled: return "uncontrolled";
    case NonCaptureReason::kDiverged: return "diverged";
    case NonCaptureReason::kRiccatiFailure: return "riccati_failure";
    case NonCaptureReason::kStoppedAboveWheelMomentum: return "stopped_above_wheel_momentum";
    case NonCaptureReason::kWheelMomentumSaturated: return "wheel_momentum_saturated";
    case NonCaptureReason::kWheelTorqueLimit: return "wheel_torque_limit";
    case NonCaptureReason::kThrustLimit: return "thrust_limit";
    case NonCaptureReason::kTimeLimitConverging: return "time_limit_converging";
    case NonCaptureReason::kNotConverging: return "not_converging";
  }
  return "unknown";
}

const char* Describe(NonCaptureReason reason) {
  switch (reason) {
    case NonCaptureReason::kNone: return "captured";
    case NonCaptureReason::kUncontrolled: return "no control law (capture not attempted)";
    case NonCaptureReason::kDiverged: return "diverged";
    case NonCaptureReason::kRiccatiFailure: return "no stabilising Riccati solution";
    case NonCaptureReason::kStoppedAboveWheelMomentum:
      return "stopped above the wheel-momentum cap";
    case NonCaptureReason::kWheelMomentumSaturated: return "wheel momentum saturated";
    case NonCaptureReason::kWheelTorqueLimit: return "wheel torque limit";
    case NonCaptureReason::kThrustLimit: return "thrust limit";
    case NonCaptureReason::kTimeLimitConverging: return "time limit (errors still shrinking)";
    case NonCaptureReason::kNotConverging: return "not converging (no limit dominant)";
  }
  return "unknown";
}

const char* ToString(ErrorTrend trend) {
  switch (trend) {
    case ErrorTrend::kUnknown: return "unknown";
    case ErrorTrend::kShrinking: return "shrinking";
    case ErrorTrend::kNotShrinking: return "not_shrinking";
  }
  return "unknown";
}

void LimitActivity::ObserveStep(const control::ControlStep& step,
                                const dynamics::ActuatorCommand& applied) {
  ++steps;
  const dynamics::ActuatorCommand& c = step.command;
  const bool torque_clipped = (applied.tau_w_C - c.tau_w_C).cwiseAbs().maxCoeff() > 0.0;
  const bool thrust_clipped = (applied.F_C - c.F_C).cwiseAbs().maxCoeff() > 0.0;
  if (torque_clipped || step.wheel_torque_limited) ++wheel_torque_steps;
  if (thrust_clipped || step.thrust_limited) ++thrust_steps;
  peak_demanded_wheel_torque =
      std::max(peak_demanded_wheel_torque, MaxAbs(step.demanded_command.tau_w_C, c.tau_w_C));
  peak_demanded_thrust = std::max(peak_demanded_thrust, MaxAbs(step.demanded_command.F_C, c.F_C));
}

void TailMaxima::Add(const std::array<double, 4>& errors) {
  if (blocks_ > 0 && in_last_ < length_) {
    std::array<double, 4>& m = max_[static_cast<std::size_t>(blocks_ - 1)];
    for (std::size_t i = 0; i < 4; ++i) m[i] = std::max(m[i], errors[i]);
    ++in_last_;
    return;
  }
  if (blocks_ == kBlocks) {  // every block full: merge neighbours, double the length
    for (int b = 0; b < kBlocks / 2; ++b) {
      for (std::size_t i = 0; i < 4; ++i) {
        max_[static_cast<std::size_t>(b)][i] = std::max(max_[static_cast<std::size_t>(2 * b)][i],
                                                        max_[static_cast<std::size_t>(2 * b + 1)][i]);
      }
    }
    blocks_ = kBlocks / 2;
    length_ *= 2;
  }
  max_[static_cast<std::size_t>(blocks_++)] = errors;
  in_last_ = 1;
}

bool TailMaxima::Windows(std::array<double, 4>* last, std::array<double, 4>* previous) const {
  const long n = blocks_ == 0 ? 0 : (blocks_ - 1) * length_ + in_last_;
  if (n < 4) return false;
  const long need = (n + 9) / 10;  // ⌈n/10⌉ samples per window
  int b = blocks_ - 1;
  auto window = [&](std::array<double, 4>* out) {
    out->fill(0.0);
    long count = 0;
    while (b >= 0 && count < need) {
      for (std::size_t i = 0; i < 4; ++i) {
        (*out)[i] = std::max((*out)[i], max_[static_cast<std::size_t>(b)][i]);
      }
      count += b == blocks_ - 1 ? in_last_ : length_;
      --b;
    }
    return count;
  };
  window(last);
  return window(previous) > 0;
}

NonCaptureDiagnosis Diagnose(RunEnd end, double end_time, const LimitActivity& a,
                             const TailMaxima& errors, const std::array<double, 4>& final_errors,
                             const std::array<double, 4>& tolerances,
                             const dynamics::ActuatorLimits& limits) {
  NonCaptureDiagnosis d;
  d.steps = a.steps;
  const double n = a.steps > 0 ? static_cast<double>(a.steps) : 1.0;
  d.wheel_torque_fraction = static_cast<double>(a.wheel_torque_steps) / n;
  d.thrust_fraction = static_cast<double>(a.thrust_steps) / n;
  d.wheel_momentum_fraction = static_cast<double>(a.wheel_momentum_steps) / n;
  d.peak_demanded_wheel_torque = a.peak_demanded_wheel_torque;
  d.peak_demanded_thrust = a.peak_demanded_thrust;
  d.wheel_torque_limit = limits.wheel_torque;
  d.thrust_limit = limits.thrust_per_axis;
  d.wheel_momentum_limit = limits.wheel_momentum;

  std::array<double, 4> last{}, previous{};
  const bool have_windows = errors.Windows(&last, &previous);
  std::array<ErrorDiagnosis*, 4> e{&d.distance, &d.speed, &d.attitude, &d.rate};
  for (std::size_t i = 0; i < 4; ++i) {
    e[i]->final_value = final_errors[i];
    e[i]->tolerance = tolerances[i];
    if (!have_windows) continue;
    e[i]->last_window_max = last[i];
    e[i]->previous_window_max = previous[i];
    e[i]->trend = last[i] < kShrinkingRatio * previous[i] ? ErrorTrend::kShrinking
                                                            : ErrorTrend::kNotShrinking;
  }
  if (end == RunEnd::kCaptured) return d;

  // The dominant limit: the largest fraction at or above the threshold (ties in this order).
  struct Limit {
    NonCaptureReason reason;
    double fraction;
    std::string detail;
  };
  const std::array<Limit, 3> candidates{{
      {NonCaptureReason::kWheelMomentumSaturated, d.wheel_momentum_fraction,
       limits.wheel_momentum ? FormatNumbers("H_max %.3g N·m·s", *limits.wheel_momentum) : ""},
      {NonCaptureReason::kWheelTorqueLimit, d.wheel_torque_fraction,
       FormatNumbers("needs %.3g N·m per wheel, has %.3g", d.peak_demanded_wheel_torque,
                     limits.wheel_torque.value_or(NAN))},
      {NonCaptureReason::kThrustLimit, d.thrust_fraction,
       FormatNumbers("needs %.3g N per axis, has %.3g", d.peak_demanded_thrust,
                     limits.thrust_per_axis.value_or(NAN))},
  }};
  const Limit* dominant = nullptr;
  for (const Limit& l : candidates) {
    if (l.fraction >= kDominantLimitFraction && (dominant == nullptr || l.fraction > dominant->fraction)) {
      dominant = &l;
    }
  }

  bool all_shrinking = true;
  std::string unconverged;
  for (std::size_t i = 0; i < 4; ++i) {
    if (e[i]->Converged()) continue;
    if (e[i]->trend != ErrorTrend::kShrinking) all_shrinking = false;
    const ErrorName& name = kErrorNames[i];
    unconverged += (unconverged.empty() ? "" : ", ") + std::string(name.name) + " " +
                   FormatNumbers("%.3g", e[i]->final_value * name.scale) + " " + name.unit +
                   FormatNumbers(" (tolerance %.3g, ", e[i]->tolerance * name.scale) +
                   (e[i]->trend == ErrorTrend::kShrinking      ? "shrinking)"
                    : e[i]->trend == ErrorTrend::kNotShrinking ? "not shrinking)"
                                                               : "trend unknown)");
  }

  switch (end) {
    case RunEnd::kCaptured: break;
    case RunEnd::kDiverged: d.reason = NonCaptureReason::kDiverged; break;
    case RunEnd::kRiccatiFailure: d.reason = NonCaptureReason::kRiccatiFailure; break;
    case RunEnd::kStoppedAboveWheelMomentum:
      d.reason = NonCaptureReason::kStoppedAboveWheelMomentum;
      break;
    case RunEnd::kUncontrolled: d.reason = NonCaptureReason::kUncontrolled; break;
    case RunEnd::kTimeLimit:
      d.reason = dominant != nullptr ? dominant->reason
                 : all_shrinking     ? NonCaptureReason::kTimeLimitConverging
                                     : NonCaptureReason::kNotConverging;
      break;
  }

  std::string& m = d.message;
  m = Describe(d.reason);
  if (d.reason == NonCaptureReason::kTimeLimitConverging ||
      d.reason == NonCaptureReason::kNotConverging) {
    m += FormatNumbers(" at t = %.4g s", end_time);
  } else if (end == RunEnd::kTimeLimit) {
    m += FormatNumbers(" (time limit t = %.4g s reached)", end_time);
  } else if (end != RunEnd::kUncontrolled) {
    m += FormatNumbers(" (run ended at t = %.4g s)", end_time);
  }
  if (dominant != nullptr) {
    m += std::string(dominant->reason == d.reason ? ": active on " : "; ") +
         (dominant->reason == d.reason ? ""
                                       : std::string(Describe(dominant->reason)) + " active on ") +
         FormatNumbers("%.0f %% of the %.0f control steps", 100.0 * dominant->fraction,
                       static_cast<double>(a.steps));
    if (!dominant->detail.empty()) m += " (" + dominant->detail + ")";
  }
  if (d.reason != NonCaptureReason::kUncontrolled && !unconverged.empty()) {
    m += "; not converged: " + unconverged;
  }
  return d;
}

}  // namespace tumbledock::sim
