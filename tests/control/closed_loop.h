#pragma once
// A minimal closed loop for the control tests (the project's runner lives in src/sim): the
// controller at a fixed rate, zero-order hold with the thrust body-fixed (F_C held in C, as the
// plant realises it), fixed-step RK4 of the truth plant, quaternions renormalised after each
// step, and the MODEL.md capture tolerances held for a dwell.
#include <algorithm>
#include <cmath>

#include "control/sdre_controller.h"
#include "core/constants.h"
#include "dynamics/plant.h"
#include "math/rk4.h"
#include "math/rotation.h"

namespace tumbledock::control::testing {

struct ClosedLoopSettings {
  double duration = 1200.0;        ///< [s]
  double control_period = 0.1;     ///< 10 Hz [s]
  int substeps = 2;                ///< RK4 steps per control period
  double distance = 0.01;          ///< capture: grip distance [m]
  double speed = 0.005;            ///< relative speed [m/s]
  double attitude = 0.5 * kDegToRad;  ///< attitude error [rad]
  double rate = 0.05 * kDegToRad;     ///< relative rate [rad/s]
  double dwell = 5.0;              ///< [s]
  bool stop_at_capture = true;
};

struct ClosedLoopResult {
  bool captured = false;
  double capture_time = 0.0;        ///< start of the confirming dwell [s]
  double end_time = 0.0;
  double peak_thrust_axis = 0.0;    ///< max_i |F_C,i| [N]
  double peak_thrust_norm = 0.0;    ///< max |F_C| [N]
  double peak_wheel_torque = 0.0;   ///< max_i |τ_w,i| [N·m]
  double peak_wheel_momentum = 0.0; ///< max |h_w| [N·m·s]
  double delta_v = 0.0;             ///< ∫|F|/m dt [m/s]
  double final_distance = 0.0, final_speed = 0.0, final_attitude = 0.0, final_rate = 0.0;
  /// Over the last 10% of the run: min and max grip distance (a standing offset shows here).
  double tail_min_distance = 1e300, tail_max_distance = 0.0;
  int care_failures = 0;
  bool finite = true;
  dynamics::PlantState final_state;
};

inline ClosedLoopResult RunClosedLoop(const dynamics::Plant& plant,
                                      const SdreController& controller,
                                      const dynamics::PlantState& initial,
                                      const ClosedLoopSettings& cfg) {
  ClosedLoopResult out;
  dynamics::PlantVector x = initial.Pack();
  const int steps = static_cast<int>(std::lround(cfg.duration / cfg.control_period));
  const double h = cfg.control_period / cfg.substeps;
  double dwell_start = -1.0;
  ControlStep previous;
  bool have_previous = false;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * cfg.control_period;
    const dynamics::PlantState s = dynamics::PlantState::Unpack(x);
    if (!x.allFinite()) {
      out.finite = false;
      out.end_time = t;
      break;
    }
    // Capture check at the sample.
    const RelativeKinematics kin = controller.Kinematics(t, s);
    const double dist = kin.r_pts_O.norm();
    const double speed = kin.v_pts_O.norm();
    const double att = math::RotationAngle(kin.q_CD);
    const double rate = kin.w_CD_C.norm();
    out.final_distance = dist;
    out.final_speed = speed;
    out.final_attitude = att;
    out.final_rate = rate;
    out.end_time = t;
    if (t >= 0.9 * cfg.duration) {
      out.tail_min_distance = std::min(out.tail_min_distance, dist);
      out.tail_max_distance = std::max(out.tail_max_distance, dist);
    }
    out.peak_wheel_momentum = std::max(out.peak_wheel_momentum, s.h_w_C.norm());
    const bool inside = dist < cfg.distance && speed < cfg.speed && att < cfg.attitude &&
                        rate < cfg.rate;
    if (inside) {
      if (dwell_start < 0.0) dwell_start = t;
      if (!out.captured && t - dwell_start >= cfg.dwell - 1e-9) {
        out.captured = true;
        out.capture_time = dwell_start;
        if (cfg.stop_at_capture) break;
      }
    } else {
      dwell_start = -1.0;
    }
    if (k == steps) break;

    const ControlStep step = controller.Compute(t, s, have_previous ? &previous : nullptr);
    if (!step.gain_valid || step.gain_from_previous) ++out.care_failures;
    previous = step;
    have_previous = true;
    const dynamics::ActuatorCommand cmd = step.command;
    out.peak_thrust_axis = std::max(out.peak_thrust_axis, cmd.F_C.cwiseAbs().maxCoeff());
    out.peak_thrust_norm = std::max(out.peak_thrust_norm, cmd.F_C.norm());
    out.peak_wheel_torque = std::max(out.peak_wheel_torque, cmd.tau_w_C.cwiseAbs().maxCoeff());
    out.delta_v += cmd.F_C.norm() / plant.model().chaser.mass * cfg.control_period;

    const auto f = [&](double tt, const dynamics::PlantVector& xx) {
      return plant.Derivative(tt, xx, cmd);
    };
    for (int j = 0; j < cfg.substeps; ++j) {
      x = math::Rk4Step(f, t + j * h, x, h);
      x.segment<4>(0).normalize();  // q_DI
      x.segment<4>(7).normalize();  // q_CI
    }
  }
  out.final_state = dynamics::PlantState::Unpack(x);
  return out;
}

}  // namespace tumbledock::control::testing
