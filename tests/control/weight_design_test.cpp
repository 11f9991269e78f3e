// The automatic weight rule (control/weight_design.h): the weights it derives realise the
// bandwidth and damping it chose in the real SDRE loop (poles of A − B·K from the controller's own
// Riccati solve, checked against the double-integrator design), capacities lower a bandwidth but
// never below its time-limit floor, and a demand no weight can remove is named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

#include "control/relative_state.h"
#include "control/sdre_controller.h"
#include "control/weight_design.h"
#include "core/constants.h"
#include "core/error.h"
#include "support/nominal_case.h"

namespace tumbledock {
namespace {

using control::DesignWeights;
using control::WeightDesign;
using control::WeightDesignInputs;

// The paper's nominal scenario (MODEL.md) as the rule sees it.
WeightDesignInputs NominalInputs() {
  WeightDesignInputs in;
  in.chaser_mass = 50.0;
  in.chaser_inertia_C = Vector3d::Constant(2.2);
  in.debris_inertia_D = Vector3d::Constant(1.1);
  in.grip_C = Vector3d(1, 1, 0);
  in.grip_D = Vector3d(1, 0, 1);
  in.w_DI_D = Vector3d(10, -10, 20) * kDegToRad;
  in.thrust_offset = 2e-3;
  in.initial_attitude_error = 0.0;
  in.initial_rate_error = in.w_DI_D.norm();
  in.initial_distance = 115.0;
  in.initial_speed = 2.0;
  in.distance_tolerance = 0.01;
  in.attitude_tolerance = 0.5 * kDegToRad;
  in.rate_tolerance = 0.05 * kDegToRad;
  in.time_limit = 600.0;
  return in;
}

TEST(WeightDesign, NominalScenarioLandsNearThePapersBandwidths) {
  // The paper's Q = I12, R̃ = 150, R_F = 100 give, for the double integrators of the rule,
  // ω_a = (4·I²·R̃)^(−1/4) = 0.136 rad/s and ω_t = (m²·R_F)^(−1/4) = 0.0447 rad/s; the rule's
  // constants were set from them (c_a = 0.3, c_t = 0.1 of Ω = 0.428 rad/s), so it lands within
  // 10 % — a regression guard of the calibration, not a proof.
  const WeightDesign d = DesignWeights(NominalInputs());
  EXPECT_NEAR(d.attitude_bandwidth, 0.136, 0.10 * 0.136);
  EXPECT_NEAR(d.translation_bandwidth, 0.0447, 0.10 * 0.0447);
  EXPECT_FALSE(d.torque_capacity_binds);
  EXPECT_FALSE(d.thrust_capacity_binds);
  EXPECT_TRUE(d.notes.empty());
  // Holding the grip point: m·Ω²·|Ω̂ × (P_D − P_C)| = 50·0.1828·0.7071 = 6.46 N (MODEL.md's 6.5 N).
  EXPECT_NEAR(d.holding_thrust, 6.46, 0.01);
}

struct Pole {
  double magnitude;  // |λ| [rad/s]
  double damping;    // −Re λ / |λ|
};

// Poles of the SDRE loop with weights (Q, R) at the capture state of a debris at rest, by
// magnitude: A − B·K from the controller's own Riccati solve, eigenvalues by Eigen.
std::vector<Pole> PolesAtCapture(const Matrix12d& Q, const Matrix6d& R, const Vector3d& inertia_C,
                                 double* orbital_rate) {
  dynamics::PlantModel model = test_support::NominalPlantModel();
  model.chaser.inertia_C = inertia_C.asDiagonal();
  const dynamics::Plant plant(model);
  control::SdreSettings settings = control::DefaultSdreSettings(model);
  settings.Q = Q;
  settings.R = R;
  const control::SdreController controller(model, settings);
  dynamics::PlantState reference = test_support::NominalInitialState(plant);
  reference.w_DI_D.setZero();
  const dynamics::PlantState at_capture = control::PlantStateFromRelative(
      plant.orbit().StateAt(0.0), Vector12d::Zero(), reference, model.chaser.grip_C,
      model.debris.grip_D);
  const control::ControlStep step = controller.Compute(0.0, at_capture);
  EXPECT_TRUE(step.gain_valid);
  const control::SdcModel sdc = controller.Factorise(0.0, at_capture);
  const Matrix12d closed = sdc.A - controller.DesignInputMatrix(sdc) * step.gain;
  const Eigen::EigenSolver<Matrix12d> eig(closed);
  std::vector<Pole> poles;
  for (int i = 0; i < 12; ++i) {
    const std::complex<double> l = eig.eigenvalues()(i);
    poles.push_back({std::abs(l), -l.real() / std::abs(l)});
  }
  std::sort(poles.begin(), poles.end(),
            [](const Pole& a, const Pole& b) { return a.magnitude < b.magnitude; });
  *orbital_rate = plant.orbit().StateAt(0.0).anomaly_rate;
  return poles;
}

// Both channels are double integrators at this state up to the orbital terms (n ≈ 1e-3 rad/s,
// against ω_t ≈ 0.03 rad/s), so the 6 attitude poles must have |λ| = ω_a and the 6 translation
// poles |λ| = ω_t, each with damping ζ.
TEST(WeightDesign, WeightsRealiseTheirBandwidthsInTheSdreLoop) {
  WeightDesignInputs in = NominalInputs();
  in.w_DI_D.setZero();
  in.chaser_inertia_C = Vector3d(2.2, 3.0, 4.5);  // per-axis R̃ must give one ω_a on every axis
  in.initial_rate_error = 0.2;
  const WeightDesign d = DesignWeights(in);
  ASSERT_GT(d.attitude_bandwidth, 2.0 * d.translation_bandwidth);
  double n = 0.0;
  const std::vector<Pole> poles = PolesAtCapture(d.Q, d.R, in.chaser_inertia_C, &n);
  // The attitude poles: 2 % on |λ| and 0.03 on ζ (what is not a double integrator at this state
  // is the orbital rate's share in the rates, n/ω_a ≈ 1 %). The translation poles: the Coriolis
  // term of the rotating O frame splits the in-plane pair to ω_t ± n (n = 1.04e-3 rad/s, 3.5 % of
  // ω_t), so |λ| is held to n·1.1 + 0.5 % of ω_t around the design.
  for (int j = 0; j < 6; ++j) {
    SCOPED_TRACE(j);
    EXPECT_NEAR(poles[j].magnitude, d.translation_bandwidth,
                1.1 * n + 0.005 * d.translation_bandwidth);
    EXPECT_NEAR(poles[j].damping, d.damping, 0.03);
    EXPECT_NEAR(poles[6 + j].magnitude, d.attitude_bandwidth, 0.02 * d.attitude_bandwidth);
    EXPECT_NEAR(poles[6 + j].damping, d.damping, 0.03);
  }
}

// The design kind's bandwidth scales on weights the rule did not make (the paper's Q = I12,
// R = diag(150·I3, 100·I3)): attitude twice as fast, translation half as fast, damping kept. The
// attitude poles (the 6 largest, well apart from the translation's after scaling) must move by
// the factor to the same 2 % / 0.03 as above; the translation poles to the orbital split.
TEST(WeightDesign, BandwidthScalesSpeedEachLoopByTheirFactorAtItsDamping) {
  const Vector3d inertia(2.2, 3.0, 4.5);
  Matrix12d Q = Matrix12d::Identity();
  Vector6d r;
  r << 150, 150, 150, 100, 100, 100;
  Matrix6d R = r.asDiagonal();
  double n = 0.0;
  const std::vector<Pole> before = PolesAtCapture(Q, R, inertia, &n);
  const double s_a = 2.0, s_t = 0.5;
  control::ScaleBandwidths(s_a, s_t, &Q, &R);
  EXPECT_DOUBLE_EQ(Q(control::kStateW, control::kStateW), 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(Q(control::kStateV, control::kStateV), 4.0);
  EXPECT_DOUBLE_EQ(Q(control::kStateQ, control::kStateQ), 1.0);
  EXPECT_DOUBLE_EQ(R(control::kInputTorque, control::kInputTorque), 150.0 / 16.0);
  EXPECT_DOUBLE_EQ(R(control::kInputForce, control::kInputForce), 100.0 * 16.0);
  const std::vector<Pole> after = PolesAtCapture(Q, R, inertia, &n);
  // Before scaling the paper's attitude poles are the 6 largest too (≈ 0.1 against ≈ 0.045).
  ASSERT_GT(before[6].magnitude, before[5].magnitude * 1.2);
  for (int j = 0; j < 6; ++j) {
    SCOPED_TRACE(j);
    EXPECT_NEAR(after[6 + j].magnitude, s_a * before[6 + j].magnitude,
                0.02 * s_a * before[6 + j].magnitude);
    EXPECT_NEAR(after[6 + j].damping, before[6 + j].damping, 0.03);
    EXPECT_NEAR(after[j].magnitude, s_t * before[j].magnitude, 2.2 * n);
  }
}

TEST(WeightDesign, ABandwidthScaleMustBePositive) {
  Matrix12d Q = Matrix12d::Identity();
  Matrix6d R = Matrix6d::Identity();
  EXPECT_THROW(control::ScaleBandwidths(0.0, 1.0, &Q, &R), std::invalid_argument);
  EXPECT_THROW(control::ScaleBandwidths(1.0, -2.0, &Q, &R), std::invalid_argument);
  EXPECT_THROW(control::ScaleBandwidths(std::nan(""), 1.0, &Q, &R), std::invalid_argument);
  EXPECT_EQ(Q, Matrix12d::Identity());
}

TEST(WeightDesign, TheTimeLimitSetsTheFloorOfASlowDebris) {
  // A debris at 0.5 deg/s: c·Ω would give a loop too slow to capture in time; the floors bring
  // the rate error to its tolerance in a quarter, and 115 m to 1 cm in half, of the limit.
  WeightDesignInputs in = NominalInputs();
  in.w_DI_D = Vector3d(0, 0, 0.5) * kDegToRad;
  in.initial_rate_error = in.w_DI_D.norm();
  const WeightDesign d = DesignWeights(in);
  const double zeta = d.damping;
  EXPECT_DOUBLE_EQ(d.translation_floor, std::log(115.0 / 0.01) / (zeta * 300.0));
  EXPECT_DOUBLE_EQ(d.attitude_floor, std::log(10.0) / (zeta * 150.0));
  EXPECT_DOUBLE_EQ(d.translation_bandwidth, d.translation_floor);
  EXPECT_DOUBLE_EQ(d.attitude_bandwidth, 3.0 * d.translation_floor);  // attitude before grip
}

TEST(WeightDesign, AWheelTorqueCapacityLowersTheAttitudeStiffnessToFit) {
  // A chaser starting 60° off: its stiffness torque I·ω_a²·θ0 is fitted to 80 % of the capacity
  // left by the tracking torque and the misalignment compensation; the despin part may saturate.
  WeightDesignInputs in = NominalInputs();
  in.initial_attitude_error = 60.0 * kDegToRad;
  const WeightDesign free = DesignWeights(in);
  in.wheel_torque_max = 0.08;  // 0.05 N·m of it go to compensating 2 mm × 25 N of thrust
  const WeightDesign d = DesignWeights(in);
  EXPECT_TRUE(d.torque_capacity_binds);
  EXPECT_LT(d.attitude_bandwidth, free.attitude_bandwidth);
  EXPECT_GE(d.attitude_bandwidth, d.attitude_floor);
  ASSERT_GT(d.attitude_bandwidth, d.attitude_floor * (1 + 1e-12)) << "fitted, not floored";
  const double stiffness = 2.2 * d.attitude_bandwidth * d.attitude_bandwidth * in.initial_attitude_error;
  const double misalignment = in.thrust_offset * d.predicted_peak_thrust;
  // Fitted at the thrust of the faster loop, then the grip loop slows with it (ω_t ≤ ω_a/3) and
  // the compensation shrinks: the sweeps only lower a bandwidth, so the fit is within the share
  // and, here, within 10 % of it (not slowed needlessly).
  EXPECT_LE(stiffness + d.tracking_torque + misalignment, 0.8 * 0.08 * (1 + 1e-12));
  EXPECT_GT(stiffness + d.tracking_torque + misalignment, 0.9 * 0.8 * 0.08);
  // The despin at full torque is named with its least duration, I·|w_CD(0)|/(τ_max − τ_track).
  EXPECT_NEAR(d.despin_time, 2.2 * in.initial_rate_error / (0.08 - d.tracking_torque), 1e-9);
  bool named = false;
  for (const std::string& note : d.notes) named = named || note.find("despin") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(WeightDesign, AThrustBelowTheHoldingForceIsNamedAsInfeasible) {
  WeightDesignInputs in = NominalInputs();
  in.thrust_max = 3.0;  // holding the grip point needs 6.46 N
  const WeightDesign d = DesignWeights(in);
  EXPECT_DOUBLE_EQ(d.translation_bandwidth, d.translation_floor);
  bool named = false;
  for (const std::string& note : d.notes) {
    named = named || (note.find("holding the grip point needs 6.46 N") != std::string::npos &&
                      note.find("no weight") != std::string::npos);
  }
  EXPECT_TRUE(named);
}

TEST(WeightDesign, ScalingMassesScalesTheWeightsOnly) {
  // Masses ×10 with every capacity ×10: the same bandwidths; Q equal, R ∝ 1/10² (the gains
  // K = R⁻¹BᵀP then give 10× the torque and force, the same accelerations).
  WeightDesignInputs in = NominalInputs();
  in.wheel_torque_max = 0.2;
  in.thrust_max = 20.0;
  const WeightDesign a = DesignWeights(in);
  in.chaser_mass *= 10;
  in.chaser_inertia_C *= 10;
  in.debris_inertia_D *= 10;
  in.wheel_torque_max = 2.0;
  in.thrust_max = 200.0;
  const WeightDesign b = DesignWeights(in);
  EXPECT_NEAR(b.attitude_bandwidth, a.attitude_bandwidth, 1e-12 * a.attitude_bandwidth);
  EXPECT_NEAR(b.translation_bandwidth, a.translation_bandwidth, 1e-12 * a.translation_bandwidth);
  EXPECT_TRUE(b.Q.isApprox(a.Q, 1e-12));
  EXPECT_TRUE((100.0 * b.R).isApprox(a.R, 1e-12));
}

TEST(WeightDesign, InputsItCannotDesignForAreConfigErrors) {
  WeightDesignInputs in = NominalInputs();
  in.chaser_mass = 0.0;
  EXPECT_THROW(DesignWeights(in), ConfigError);
  in = NominalInputs();
  in.time_limit = 0.0;
  EXPECT_THROW(DesignWeights(in), ConfigError);
}

}  // namespace
}  // namespace tumbledock
