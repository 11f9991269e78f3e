#pragma once
/// The quantities of a closed-loop run the probabilistic kinds ask about (reliability: P(q > t);
/// sensitivity: which inputs drive q), each with its unit in its name, how it is read from a run's
/// metrics, and the mission capacity it is compared with by default.
///
/// Runs are made with the actuator limits lifted (WithLimitsLifted), so a peak is a demand: a
/// limited run equals the lifted one until it first touches a limit, hence "demand > capacity" is
/// "the limited run hits its limit" (the feasibility study's rule, feasibility/feasibility_settings.h).
///
///   peak_wheel_momentum_Nms  the envelope's measure: |h_w| (ball) or max_i |h_w,i| (box)
///   peak_wheel_torque_Nm     max_i |τ_w,i|
///   peak_thrust_N            max_i |F_C,i|
///   delta_v_m_s              ∫|F|/m dt
///   capture_time_s           the capture time; a run that does not capture counts as the run's
///                            duration (censored: "later than the time allowed")
/// A run without a usable value (no stabilising Riccati solution, divergence) has none: NaN.
#include <optional>
#include <string>
#include <vector>

#include "scenario/simulation_spec.h"

namespace tumbledock::scenario {

enum class RunQuantity { kPeakWheelMomentum, kPeakWheelTorque, kPeakThrust, kDeltaV, kCaptureTime };

struct RunQuantityInfo {
  RunQuantity quantity;
  const char* name;         ///< as studies and reports name it
  const char* description;  ///< one line for reports
};

/// Every quantity, in the order of RunQuantity.
const std::vector<RunQuantityInfo>& RunQuantities();
const char* ToString(RunQuantity quantity);
std::optional<RunQuantity> RunQuantityNamed(const std::string& name);
std::vector<std::string> RunQuantityNames();

/// The quantity of a finished run (NaN for a numerical failure; see the file comment).
double QuantityOf(const sim::RunMetrics& metrics, RunQuantity quantity, const SimulationSpec& spec);

/// What the mission has of it: H_max, the wheel torque, the thrust per axis (as the study gives
/// them, before lifting), the run's duration for the capture time; none for delta-v or a limit not
/// given.
std::optional<double> CapacityOf(const SimulationSpec& spec, RunQuantity quantity);

/// The spec with the limits lifted so its peaks are demands: the wheel-momentum envelope always;
/// the torque and thrust limits unless the controller scales its command into them
/// (ControllerScalesIntoLimits).
SimulationSpec WithLimitsLifted(SimulationSpec spec);

}  // namespace tumbledock::scenario
