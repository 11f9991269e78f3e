#include "control/weight_design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "control/relative_state.h"
#include "core/error.h"
#include "core/format.h"

namespace tumbledock::control {
namespace {

// Sweeps of the capacity fit: each one can only lower a bandwidth towards its floor, so the
// iteration settles in a few; the cap only guards against a cycle.
constexpr int kMaxCapacitySweeps = 50;

/// The largest ω ≥ 0 with k2·ω² + k1·ω ≤ budget (k1, k2 ≥ 0); +∞ when nothing grows with ω.
double LargestBandwidthWithin(double k2, double k1, double budget) {
  if (budget <= 0.0) return 0.0;
  if (k2 <= 0.0 && k1 <= 0.0) return std::numeric_limits<double>::infinity();
  if (k2 <= 0.0) return budget / k1;
  return (-k1 + std::sqrt(k1 * k1 + 4.0 * k2 * budget)) / (2.0 * k2);
}

/// Bandwidth that shrinks an error from e0 to its tolerance in `time` at decay rate ζ·ω.
double FloorBandwidth(double error_ratio, double damping, double time) {
  return std::log(std::max(error_ratio, std::exp(1.0))) / (damping * time);
}

struct Predicted {
  double stiffness_torque = 0.0;  // I_max·ω_a²·θ0: what the attitude error asks [N·m]
  double despin_torque = 0.0;     // I_max·2ζ·ω_a·|w_CD(0)|: what the rate error asks [N·m]
  double torque = 0.0;            // the unlimited peak [N·m]
  double stiffness_thrust = 0.0;  // m·ω_t²·|ρ0| [N]
  double thrust = 0.0;            // the unlimited peak |F| [N]
  double coupling = 0.0;          // m·|P_C|·τ'/I_min with τ' within the capacity [N]
};

void CheckInputs(const WeightDesignInputs& in) {
  std::vector<ConfigIssue> issues;
  auto require = [&](bool ok, const char* what) {
    if (!ok) issues.push_back({"", "", std::string("automatic weights: ") + what});
  };
  require(in.chaser_mass > 0.0 && std::isfinite(in.chaser_mass), "chaser mass must be > 0");
  require(in.chaser_inertia_C.minCoeff() > 0.0 && in.chaser_inertia_C.allFinite(),
          "chaser principal inertia must be > 0");
  require(in.debris_inertia_D.minCoeff() > 0.0 && in.debris_inertia_D.allFinite(),
          "debris principal inertia must be > 0");
  require(in.distance_tolerance > 0.0 && in.attitude_tolerance > 0.0 && in.rate_tolerance > 0.0,
          "capture tolerances (distance, attitude, rate) must be > 0");
  require(in.time_limit > 0.0 && std::isfinite(in.time_limit), "time limit must be > 0");
  require(in.w_DI_D.allFinite() && in.grip_C.allFinite() && in.grip_D.allFinite() &&
              std::isfinite(in.initial_attitude_error) && std::isfinite(in.initial_rate_error) &&
              std::isfinite(in.initial_distance) && std::isfinite(in.initial_speed) &&
              std::isfinite(in.thrust_offset),
          "spin, grip points, offset and initial errors must be finite");
  if (!issues.empty()) throw ConfigError(std::move(issues));
}

}  // namespace

WeightDesign DesignWeights(const WeightDesignInputs& in, const WeightRule& rule) {
  CheckInputs(in);
  const double m = in.chaser_mass;
  const double zeta = rule.damping;
  const double I_max = in.chaser_inertia_C.maxCoeff();
  const double I_min = in.chaser_inertia_C.minCoeff();
  const double spin = in.w_DI_D.norm();
  const double theta0 = in.initial_attitude_error;
  const double rate0 = in.initial_rate_error;

  WeightDesign d;
  d.damping = zeta;
  // What the feedforward needs whatever the weights: circling the debris' centre of mass with the
  // grip points together (attitudes matched), and turning the chaser with the debris.
  const Vector3d spin_axis = spin > 0.0 ? Vector3d(in.w_DI_D / spin) : Vector3d::Zero();
  d.holding_thrust = m * spin * spin * spin_axis.cross(in.grip_D - in.grip_C).norm();
  const Vector3d I_D = in.debris_inertia_D;
  const Vector3d w_dot_D = -(in.w_DI_D.cross(I_D.cwiseProduct(in.w_DI_D))).cwiseQuotient(I_D);
  // With the wheels absorbing it, the chaser's total angular momentum H0 stays what it was: the
  // gyroscopic torque of turning with the debris is Ω × H0 (zero from rest with empty wheels),
  // and what is left is I_C·ẇ_DI.
  d.tracking_torque = I_max * w_dot_D.norm() + spin * in.initial_total_momentum;

  d.attitude_floor =
      FloorBandwidth(std::max(rate0 / in.rate_tolerance, theta0 / in.attitude_tolerance), zeta,
                     rule.attitude_time_share * in.time_limit);
  d.translation_floor = FloorBandwidth(in.initial_distance / in.distance_tolerance, zeta,
                                       rule.translation_time_share * in.time_limit);
  double w_t = std::max(rule.translation_per_spin * spin, d.translation_floor);
  double w_a = std::max({rule.attitude_per_spin * spin, d.attitude_floor,
                         rule.attitude_over_translation * w_t});
  const double w_a_start = w_a;
  const double w_t_start = w_t;

  const double grip_lever = in.grip_C.norm();
  auto predict = [&]() {
    Predicted p;
    p.stiffness_torque = I_max * w_a * w_a * theta0;
    p.despin_torque = I_max * 2.0 * zeta * w_a * rate0;
    double feedback_torque = p.stiffness_torque + p.despin_torque;
    // Under kCancelWithThrust the thrust also cancels the grip point's push from the torque, of
    // which the limits let through at most the capacity.
    if (in.wheel_torque_max) feedback_torque = std::min(feedback_torque, *in.wheel_torque_max);
    p.coupling = m * grip_lever * feedback_torque / I_min;
    p.stiffness_thrust = m * w_t * w_t * in.initial_distance;
    p.thrust = d.holding_thrust + p.coupling + p.stiffness_thrust +
               m * 2.0 * zeta * w_t * in.initial_speed;
    p.torque = p.stiffness_torque + p.despin_torque + d.tracking_torque +
               in.thrust_offset * p.thrust;
    return p;
  };

  // Only the stiffness terms are fitted to the capacities: a saturated stiffness overshoots (the
  // error builds speed at full authority and the linear law brakes too late), while a saturated
  // rate term is a despin or a braking at full authority, which the scaled command does well.
  const double eta = rule.capacity_share;
  for (int sweep = 0; sweep < kMaxCapacitySweeps; ++sweep) {
    bool changed = false;
    Predicted p = predict();
    if (in.wheel_torque_max) {
      const double budget =
          eta * *in.wheel_torque_max - d.tracking_torque - in.thrust_offset * p.thrust;
      if (p.stiffness_torque > budget) {
        const double fit = std::max(
            LargestBandwidthWithin(I_max * theta0, 0.0, budget), d.attitude_floor);
        if (fit < w_a) {
          w_a = fit;
          d.torque_capacity_binds = changed = true;
        }
      }
    }
    if (w_a < rule.attitude_over_translation * w_t) {
      const double slower = std::max(w_a / rule.attitude_over_translation, d.translation_floor);
      if (slower < w_t) {
        w_t = slower;
        changed = true;
      }
    }
    p = predict();
    if (in.thrust_max) {
      const double budget = eta * *in.thrust_max - d.holding_thrust - p.coupling;
      if (p.stiffness_thrust > budget) {
        const double fit = std::max(
            LargestBandwidthWithin(m * in.initial_distance, 0.0, budget), d.translation_floor);
        if (fit < w_t) {
          w_t = fit;
          d.thrust_capacity_binds = changed = true;
        }
      }
    }
    if (!changed) break;
  }

  const Predicted p = predict();
  d.attitude_bandwidth = w_a;
  d.translation_bandwidth = w_t;
  d.predicted_peak_wheel_torque = p.torque;
  d.predicted_peak_thrust = p.thrust;

  if (d.torque_capacity_binds) {
    d.notes.push_back(
        FormatNumbers("attitude bandwidth lowered from %.4g to %.4g rad/s to fit the "
                      "wheel torque (attitude stiffness)",
                      w_a_start, w_a));
  }
  if (d.thrust_capacity_binds) {
    d.notes.push_back(
        FormatNumbers("translation bandwidth lowered from %.4g to %.4g rad/s to fit the "
                      "thrust (approach stiffness)",
                      w_t_start, w_t));
  }
  if (in.thrust_max && d.holding_thrust > *in.thrust_max) {
    d.notes.push_back(
        FormatNumbers("holding the grip point needs %.3g N (m·Ω²·|Ω̂ × (P_D − P_C)|), more "
                      "than the %.3g N per axis the thrusters give: no weight can make "
                      "this capture",
                      d.holding_thrust, *in.thrust_max));
  } else if (in.thrust_max && p.thrust > *in.thrust_max) {
    d.notes.push_back(
        FormatNumbers("the approach asks %.3g N at first, more than the %.3g N per axis: "
                      "it starts thrust-limited (the command is scaled into the limit)",
                      p.thrust, *in.thrust_max));
  }
  if (in.wheel_torque_max && d.tracking_torque > *in.wheel_torque_max) {
    d.notes.push_back(
        FormatNumbers("turning with the debris needs %.3g N·m, more than the %.3g N·m per "
                      "wheel: no weight can make this capture",
                      d.tracking_torque, *in.wheel_torque_max));
  } else if (in.wheel_torque_max && p.torque > *in.wheel_torque_max) {
    d.despin_time = I_max * rate0 / (*in.wheel_torque_max - d.tracking_torque);
    d.notes.push_back(
        FormatNumbers("the acquisition asks %.3g N·m at first, more than the %.3g N·m per "
                      "wheel: it starts torque-limited, and the despin alone takes at "
                      "least I·|w_CD(0)|/(τ_max − τ_track) = %.3g s",
                      p.torque, *in.wheel_torque_max, d.despin_time));
  }

  // The LQR weights of the two double integrators (file comment, step 4).
  const double q_rho = 1.0;
  const double attitude_tolerance_qv = std::sin(0.5 * in.attitude_tolerance);
  const double q_q = q_rho * std::pow(in.distance_tolerance / attitude_tolerance_qv, 2);
  const double velocity_factor = 4.0 * zeta * zeta - 2.0;
  d.Q.setZero();
  d.R.setZero();
  for (int i = 0; i < 3; ++i) {
    const double I_i = in.chaser_inertia_C(i);
    d.Q(kStateQ + i, kStateQ + i) = q_q;
    d.Q(kStateW + i, kStateW + i) = q_q * velocity_factor / (4.0 * w_a * w_a);
    d.Q(kStateR + i, kStateR + i) = q_rho;
    d.Q(kStateV + i, kStateV + i) = q_rho * velocity_factor / (w_t * w_t);
    d.R(kInputTorque + i, kInputTorque + i) = q_q / (4.0 * I_i * I_i * std::pow(w_a, 4));
    d.R(kInputForce + i, kInputForce + i) = q_rho / (m * m * std::pow(w_t, 4));
  }
  return d;
}

void ScaleBandwidths(double attitude_scale, double translation_scale, Matrix12d* Q, Matrix6d* R) {
  if (!(attitude_scale > 0.0) || !(translation_scale > 0.0) || !std::isfinite(attitude_scale) ||
      !std::isfinite(translation_scale)) {
    throw std::invalid_argument("bandwidth scales must be finite and > 0");
  }
  // As congruences (Q' = S·Q·S, R' = T·R·T), so weights with cross terms scale consistently.
  Vector12d S = Vector12d::Ones();
  Vector6d T = Vector6d::Ones();
  S.segment<3>(kStateW).setConstant(1.0 / attitude_scale);
  S.segment<3>(kStateV).setConstant(1.0 / translation_scale);
  T.segment<3>(kInputTorque).setConstant(1.0 / (attitude_scale * attitude_scale));
  T.segment<3>(kInputForce).setConstant(1.0 / (translation_scale * translation_scale));
  *Q = S.asDiagonal() * *Q * S.asDiagonal();
  *R = T.asDiagonal() * *R * T.asDiagonal();
}

}  // namespace tumbledock::control
