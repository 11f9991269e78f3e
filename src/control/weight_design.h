#pragma once
/// Scale-aware SDRE weights ("auto"): Q and R derived from the scenario, so that any chaser and
/// debris get closed-loop bandwidths that suit the debris' rate, the time limit and the actuator
/// capacities (derivation in docs/sdre.md, "Automatic weights").
///
/// The rule, per channel of the 12-state (under kCancelWithThrust both channels are, to first
/// order, double integrators: ÿ = b·u with y = q_v, b = 1/(2·I_i) for attitude and y = ρ_i,
/// b = 1/m for translation):
///  1. Bryson normalisation: one capture tolerance of attitude error costs as much as one of grip
///     distance: Q_ρ = 1 [1/m²], Q_q = (d_tol / sin(θ_tol/2))².
///  2. Bandwidths: ω_t = max(c_t·Ω, ω_t,min), ω_a = max(c_a·Ω, ω_a,min, r·ω_t) with Ω the
///     debris' rate and the floors the bandwidths that bring the initial errors to their
///     tolerances in a share of the time limit.
///  3. Capacities: the stiffness part of the predicted peaks (I·ω_a²·θ0, m·ω_t²·|ρ0|, with
///     what the feedforward needs anyway) is fitted to the wheel-torque and thrust capacities; a
///     channel whose stiffness does not fit is slowed until it does, never below its floor. The
///     rate part (a despin, a braking) may saturate: the controller scales the command into the
///     limits (SdreSettings::scale_into_limits) and the rule reports the despin time.
///  4. LQR of the double integrator with natural frequency ω and damping ζ: Q_y = q, Q_ẏ =
///     q·(4ζ² − 2)/ω², R = q·b²/ω⁴; so R̃_i = Q_q/(4·I_i²·ω_a⁴), Q_ω = Q_q·(4ζ² − 2)/(4·ω_a²),
///     R_F = 1/(m²·ω_t⁴), Q_v = (4ζ² − 2)/ω_t².
/// The result is invariant under a change of units (mass or length scaled with everything that
/// carries them): the same bandwidths, so the same closed-loop response.
#include <optional>
#include <string>
#include <vector>

#include "core/eigen_types.h"

namespace tumbledock::control {

/// What the rule reads from a scenario (SI; frames as named).
struct WeightDesignInputs {
  double chaser_mass = 0.0;                        ///< m [kg]
  Vector3d chaser_inertia_C = Vector3d::Zero();    ///< principal moments of I_C [kg·m²]
  Vector3d grip_C = Vector3d::Zero();              ///< P_C [m]
  Vector3d grip_D = Vector3d::Zero();              ///< P_D [m]
  Vector3d debris_inertia_D = Vector3d::Zero();    ///< principal moments of I_D [kg·m²]
  Vector3d w_DI_D = Vector3d::Zero();              ///< debris rate at t = 0 [rad/s]
  double thrust_offset = 0.0;                      ///< |d̂| the controller compensates [m]
  double initial_attitude_error = 0.0;             ///< angle of q_CD(0) [rad]
  double initial_rate_error = 0.0;                 ///< |w_CD(0)| [rad/s]
  double initial_distance = 0.0;                   ///< |r_pts(0)| [m]
  double initial_speed = 0.0;                      ///< |v_pts(0)| [m/s]
  double initial_total_momentum = 0.0;             ///< |I_C·w_CI(0) + h_w(0)| [N·m·s]
  std::optional<double> wheel_torque_max;          ///< per wheel [N·m]
  std::optional<double> thrust_max;                ///< per axis [N]
  double distance_tolerance = 0.01;                ///< [m]
  double attitude_tolerance = 0.0;                 ///< [rad]
  double rate_tolerance = 0.0;                     ///< [rad/s]
  double time_limit = 0.0;                         ///< [s]
};

/// The rule's constants (docs/sdre.md gives the reasons).
struct WeightRule {
  double damping = 0.8;                  ///< ζ of both channels
  double attitude_per_spin = 0.3;        ///< c_a: ω_a / Ω (the paper's weights give 0.32)
  double translation_per_spin = 0.1;     ///< c_t: ω_t / Ω (the paper's weights give 0.10)
  double attitude_over_translation = 3;  ///< r: attitude settles before the grip point does
  /// Shares of the time limit in which the floors bring attitude and rate, and the grip point, to
  /// their tolerances: the capture is designed for half the limit, leaving the rest for the
  /// saturated acquisition and the dwell.
  double attitude_time_share = 0.25;
  double translation_time_share = 0.5;
  double capacity_share = 0.8;           ///< of a capacity the predicted peak may use
};

/// What the rule chose and why.
struct WeightDesign {
  Matrix12d Q = Matrix12d::Identity();
  Matrix6d R = Matrix6d::Identity();
  double attitude_bandwidth = 0.0;       ///< ω_a [rad/s]
  double translation_bandwidth = 0.0;    ///< ω_t [rad/s]
  double damping = 0.0;                  ///< ζ
  double attitude_floor = 0.0;           ///< ω_a,min from the time limit [rad/s]
  double translation_floor = 0.0;        ///< ω_t,min from the time limit [rad/s]
  double holding_thrust = 0.0;           ///< m·Ω²·|Ω̂ × (P_D − P_C)|: holding the grip point [N]
  double tracking_torque = 0.0;          ///< I_C·|ẇ_DI| + Ω·|H0|: turning with the debris [N·m]
  double predicted_peak_wheel_torque = 0.0;  ///< unlimited, at t = 0 [N·m]
  double predicted_peak_thrust = 0.0;        ///< unlimited, at t = 0, |F| [N]
  double despin_time = 0.0;              ///< at full torque, when the acquisition saturates [s]
  bool torque_capacity_binds = false;    ///< ω_a was lowered to fit the wheel torque
  bool thrust_capacity_binds = false;    ///< ω_t (or ω_a) was lowered to fit the thrust
  /// Readable findings: a capacity that binds or that even the floor bandwidths exceed, and a
  /// demand no weight can remove (holding force above the thrust, tracking torque above the
  /// wheels').
  std::vector<std::string> notes;
};

/// Applies the rule. Throws ConfigError for inputs it cannot design for (non-positive mass,
/// inertia, tolerances or time limit).
WeightDesign DesignWeights(const WeightDesignInputs& in, const WeightRule& rule = {});

/// Speeds the attitude channel by `attitude_scale` and the translation channel by
/// `translation_scale` at unchanged damping, whatever the weights: Q_ω ÷ s_a², R̃ ÷ s_a⁴ and
/// Q_v ÷ s_t², R_F ÷ s_t⁴ (Q_q, Q_ρ kept). Why: for the double integrator ÿ = b·u with weights
/// (q, q_ẏ, R) the LQR loop has ω⁴ = b²·q/R and (2ζω)² = b²·q_ẏ/R + 2ω², so this substitution
/// gives ω' = s·ω and ζ' = ζ exactly — the same response s times faster (docs/sdre.md §11). The
/// design kind searches these scales. Throws std::invalid_argument for a scale that is not > 0.
void ScaleBandwidths(double attitude_scale, double translation_scale, Matrix12d* Q, Matrix6d* R);

}  // namespace tumbledock::control
