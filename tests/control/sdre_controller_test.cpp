// The SDRE controller: at the equilibrium x = 0 its gain is the LQR gain of the truth plant's
// linearisation (with the feedforward closing the exogenous terms); the feedforward holds the
// grip point; failures of the Riccati solve degrade to the last gain or the feedforward and never
// to NaN; bad weights are configuration errors; the SDC model allocates nothing.
#include "control/sdre_controller.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>

#include "core/error.h"
#include "math/rk4.h"
#include "math/rotation.h"
#include "support/controller_oracles.h"
#include "support/eigen_oracles.h"
#include "support/nominal_case.h"

// Counting global allocator: the SDC model must not touch the heap (STYLE.md hot-path rule).
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
// noinline: GCC would otherwise inline the free() into callers whose new it also sees and warn
// (-Wmismatched-new-delete) although the pair is consistent.
[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tumbledock::control {
namespace {

using test_support::NominalInitialState;
using test_support::NominalPlantModel;
using test_support::RateOfRelativeState;

// Inner finite difference along the plant (see sdc_factorisation_test.cpp): ≈ 1e-14 absolute
// near x = 0, where the state values are O(δ) and the intermediate quantities O(1 m).
constexpr double kFdStep = 0.02;
// Outer 4th-order central difference in x: truncation δ⁴·|F⁽⁵⁾| and inner error / δ are both
// ≲ 1e-10 of ‖A‖ with δ = 1e-3 (in each unit of x).
constexpr double kJacobianStep = 1e-3;
constexpr double kJacobianTolerance = 1e-8;  // relative to ‖A(0)‖
// LQR gain from the finite-difference Jacobian vs the SDRE gain: the Jacobian's 1e-8 relative
// error is amplified by the CARE's condition number (≲ 1e3 here).
constexpr double kGainTolerance = 1e-5;
// The same CARE solved twice (project solver vs the eigenvector reference): solver accuracy.
constexpr double kCareAgreement = 1e-7;
// B·u_ff + d = 0 by construction: round-off of |d| ≈ 0.1.
constexpr double kRoundOff = 1e-13;
// The truth rate of x at x = 0 under the feedforward: the inner FD's error on |x| ~ 1e-16 values
// built from O(1) quantities, ε·|p|/h·(stencil sum) ≈ 1e-13.
constexpr double kHoldTolerance = 1e-11;

dynamics::PlantState EquilibriumState(const dynamics::Plant& plant, double t) {
  dynamics::PlantState reference = NominalInitialState(plant);
  // Wheels as after a capture from rest: total chaser momentum zero.
  reference.h_w_C = -plant.model().chaser.inertia_C * reference.w_DI_D;
  return PlantStateFromRelative(plant.orbit().StateAt(t), Vector12d::Zero(), reference,
                                plant.model().chaser.grip_C, plant.model().debris.grip_D);
}

/// Truth rate of x at the plant state whose relative state is x (debris, wheels, t fixed), with
/// the command u_ff(x) + T(x)·v for a design input v (T: SdreController::PhysicalInput).
Vector12d TruthRate(const SdreController& controller, const dynamics::Plant& plant, double t,
                    const dynamics::PlantState& reference, const Vector12d& x, const Vector6d& v) {
  const dynamics::PlantState s = PlantStateFromRelative(
      plant.orbit().StateAt(t), x, reference, plant.model().chaser.grip_C,
      plant.model().debris.grip_D);
  const SdcModel model = controller.Factorise(t, s);
  const Vector6d u_total = controller.Feedforward(model) + controller.PhysicalInput(model, v);
  const dynamics::ActuatorCommand command =
      controller.CommandFromInput(controller.Kinematics(t, s), u_total);
  return RateOfRelativeState(controller, plant, t, s, command, kFdStep);
}

template <class F>
Matrix12d CentralJacobian(const F& f) {
  Matrix12d J;
  for (int i = 0; i < 12; ++i) {
    const double d = kJacobianStep;
    Vector12d e = Vector12d::Zero();
    e(i) = 1.0;
    J.col(i) = (-f(2.0 * d * e) + 8.0 * f(d * e) - 8.0 * f(-d * e) + f(-2.0 * d * e)) / (12.0 * d);
  }
  return J;
}

class EquilibriumGain : public ::testing::TestWithParam<CouplingTreatment> {};

TEST_P(EquilibriumGain, IsTheLqrGainOfTheLinearisation) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  SdreSettings settings = DefaultSdreSettings(model);
  settings.coupling = GetParam();
  settings.hold_period = 0.0;  // the instantaneous law: its gain is what is compared
  const SdreController controller(model, settings);
  const double t = 250.0;
  const dynamics::PlantState s0 = EquilibriumState(plant, t);
  const SdcModel sdc = controller.Factorise(t, s0);
  ASSERT_LT(sdc.x.norm(), kRoundOff);

  // (a) Jacobian of the factorised part A(x)·x at 0 (the SDC's own linearisation).
  const Matrix12d J_sdc = CentralJacobian([&](const Vector12d& x) -> Vector12d {
    const dynamics::PlantState s = PlantStateFromRelative(
        plant.orbit().StateAt(t), x, s0, model.chaser.grip_C, model.debris.grip_D);
    const SdcModel m = controller.Factorise(t, s);
    return m.A * m.x;
  });
  EXPECT_LT((J_sdc - sdc.A).norm(), kJacobianTolerance * sdc.A.norm())
      << "J_sdc − A(0):\n" << (J_sdc - sdc.A);

  // (b) Jacobian of the truth plant's rate of x with the feedforward u_ff(x) applied, and its
  // matrix for the design input (exact by FD: the plant is affine in the command without
  // limits). It must be the design matrix B_d: B(0) with B_ρ̇τ cancelled by the thrust, or B(0).
  const Matrix12d J_truth = CentralJacobian([&](const Vector12d& x) -> Vector12d {
    return TruthRate(controller, plant, t, s0, x, Vector6d::Zero());
  });
  EXPECT_LT((J_truth - sdc.A).norm(), kJacobianTolerance * sdc.A.norm())
      << "J_truth − A(0):\n" << (J_truth - sdc.A) << "\nA(0):\n" << sdc.A;
  Matrix12x6d B_truth;
  for (int j = 0; j < 6; ++j) {
    Vector6d e = Vector6d::Zero();
    e(j) = 1e-2;
    B_truth.col(j) = (TruthRate(controller, plant, t, s0, Vector12d::Zero(), e) -
                      TruthRate(controller, plant, t, s0, Vector12d::Zero(), -e)) /
                     2e-2;
  }
  const Matrix12x6d B_design = controller.DesignInputMatrix(sdc);
  EXPECT_LT((B_truth - B_design).norm(), kJacobianTolerance * B_design.norm())
      << "B_truth − B_d(0):\n" << (B_truth - B_design);

  // (c) The gains.
  const ControlStep step = controller.Compute(t, s0);
  ASSERT_TRUE(step.gain_valid) << riccati::ToString(step.care_status);
  const Matrix6d R_inv = controller.settings().R.inverse();
  const Eigen::MatrixXd P_lqr =
      test_support::ReferenceCare(J_truth, B_truth, controller.settings().Q, controller.settings().R);
  ASSERT_TRUE(P_lqr.allFinite());
  const Matrix6x12d K_lqr = R_inv * B_truth.transpose() * P_lqr;
  const double gain_error = (step.gain - K_lqr).norm() / K_lqr.norm();
  EXPECT_LT(gain_error, kGainTolerance) << "K_sdre:\n" << step.gain << "\nK_lqr:\n" << K_lqr;
  const Eigen::MatrixXd P_ref =
      test_support::ReferenceCare(sdc.A, B_design, controller.settings().Q, controller.settings().R);
  const Matrix6x12d K_ref = R_inv * B_design.transpose() * P_ref;
  const double solver_error = (step.gain - K_ref).norm() / K_ref.norm();
  EXPECT_LT(solver_error, kCareAgreement) << "K_sdre:\n" << step.gain << "\nK_ref:\n" << K_ref;
  std::printf("equilibrium (%s): |J_truth − A(0)|/|A| = %.3e, |K_sdre − K_lqr|/|K| = %.3e, "
              "solver vs reference %.3e, |K| = %.4g\n",
              ToString(GetParam()), (J_truth - sdc.A).norm() / sdc.A.norm(), gain_error,
              solver_error, K_lqr.norm());
  // The closed loop of the linearisation is Hurwitz.
  // Eigen::EigenSolver<Matrix12d>, compiled once (support/eigen_oracles.h).
  const Eigen::Matrix<std::complex<double>, 12, 1> eigenvalues =
      test_support::GeneralEigenvalues<12>(sdc.A - B_design * step.gain,
                                           /*compute_eigenvectors=*/true);
  EXPECT_LT(eigenvalues.real().maxCoeff(), 0.0) << eigenvalues.transpose();
}

INSTANTIATE_TEST_SUITE_P(Coupling, EquilibriumGain,
                         ::testing::Values(CouplingTreatment::kCancelWithThrust,
                                           CouplingTreatment::kInRiccati),
                         [](const ::testing::TestParamInfo<CouplingTreatment>& info) {
                           return std::string(ToString(info.param));
                         });

TEST(SdreController, FeedforwardHoldsTheGripPoint) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  SdreSettings settings = DefaultSdreSettings(model);
  settings.hold_period = 0.0;  // the instantaneous feedforward: B·u_ff(t) = −d(t)
  const SdreController controller(model, settings);
  for (double t : {0.0, 250.0, 3000.0}) {
    const dynamics::PlantState s0 = EquilibriumState(plant, t);
    const SdcModel sdc = controller.Factorise(t, s0);
    const ControlStep step = controller.Compute(t, s0);
    ASSERT_TRUE(step.command.F_C.allFinite());
    // Model: A·0 + B·u_ff + d = 0.
    const Vector12d model_rate = sdc.A * sdc.x + sdc.B * step.u + sdc.d;
    EXPECT_LT(model_rate.norm(), kRoundOff) << model_rate.transpose();
    // Truth: the plant's rate of x under the command is zero: the grip point is held.
    const Vector12d truth_rate = RateOfRelativeState(controller, plant, t, s0, step.command,
                                                     kFdStep);
    EXPECT_LT(truth_rate.norm(), kHoldTolerance) << truth_rate.transpose();
    std::printf("x = 0, t = %.0f s: |model rate| %.2e, |truth rate| %.2e, |F_C| %.4f N\n", t,
                model_rate.norm(), truth_rate.norm(), step.command.F_C.norm());
    // It takes the centripetal force of circling the debris' centre: m·|w × (w × (P_D − P_C))|
    // (C aligned with D, spherical debris with constant w), ≈ 6.5 N (MODEL.md).
    const Vector3d w = s0.w_DI_D;
    const Vector3d arm = model.debris.grip_D - model.chaser.grip_C;
    const double centripetal = model.chaser.mass * w.cross(w.cross(arm)).norm();
    // Orbital terms (Ω ≈ 1e-3 rad/s, gravity gradient ≈ 1e-6 /s²) change it by < 0.05 N.
    EXPECT_NEAR(step.command.F_C.norm(), centripetal, 0.05) << step.command.F_C.transpose();
    EXPECT_NEAR(centripetal, 6.46, 0.01);
  }
}

// Over one zero-order hold the exogenous terms turn with the debris (≈ 0.43 rad/s): the
// hold-aware feedforward (evaluated at t + T/2 on the predicted state) keeps the grip point far
// better than the instantaneous one. Misaligned thrust and loaded wheels, as in an approach.
TEST(SdreController, HoldAwareFeedforwardHoldsTheGripPointOverTheHold) {
  dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  dynamics::PlantState s0 = EquilibriumState(plant, 250.0);
  s0.h_w_C += Vector3d(0.8, -0.5, 0.6);  // momentum accumulated from the misalignment torque
  constexpr double kHold = 0.1;
  double drift[2] = {0.0, 0.0};
  for (int mode = 0; mode < 2; ++mode) {
    SdreSettings settings = DefaultSdreSettings(model);
    settings.hold_period = mode == 0 ? 0.0 : kHold;
    const SdreController controller(model, settings);
    const ControlStep step = controller.Compute(250.0, s0);
    const auto f = [&](double tt, const dynamics::PlantVector& xx) {
      return plant.Derivative(tt, xx, step.command);
    };
    dynamics::PlantVector x = s0.Pack();
    for (int j = 0; j < 10; ++j) x = math::Rk4Step(f, 250.0 + j * kHold / 10, x, kHold / 10);
    const Vector12d x1 = controller.RelativeState(250.0 + kHold, dynamics::PlantState::Unpack(x));
    // Scale each block by the one-hold excursion it would have without any control effort.
    drift[mode] = x1.segment<3>(kStateW).norm() + x1.segment<3>(kStateV).norm();
  }
  std::printf("state change over one hold from x = 0: instantaneous ff %.3e, hold-aware %.3e\n",
              drift[0], drift[1]);
  EXPECT_LT(drift[1], 0.05 * drift[0]) << drift[0] << " vs " << drift[1];
}

TEST(SdreController, PureFeedbackLeavesTheGripPointDrifting) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  SdreSettings settings = DefaultSdreSettings(model);
  settings.feedforward = false;
  const SdreController controller(model, settings);
  const dynamics::PlantState s0 = EquilibriumState(plant, 250.0);
  const ControlStep step = controller.Compute(250.0, s0);
  EXPECT_LT(step.u.norm(), kRoundOff);  // −K·0
  const SdcModel sdc = controller.Factorise(250.0, s0);
  const Vector12d truth_rate = RateOfRelativeState(controller, plant, 250.0, s0, step.command,
                                                   kFdStep);
  // The grip point accelerates away at the centripetal acceleration (≈ 0.13 m/s²).
  EXPECT_GT(truth_rate.segment<3>(kStateV).norm(), 0.1) << truth_rate.transpose();
  EXPECT_LT((truth_rate - sdc.d).norm(), 1e-9 * sdc.d.norm());
}

TEST(SdreController, FailedSolveFallsBackToPreviousGainOrFeedforward) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  const dynamics::PlantState s = NominalInitialState(plant);
  const SdreController good(model, DefaultSdreSettings(model));
  const ControlStep previous = good.Compute(0.0, s);
  ASSERT_TRUE(previous.gain_valid);
  ASSERT_FALSE(previous.gain_from_previous);

  // At a 180° attitude error (q4 = 0) A_qω = ½[q_v×] is singular: the q_v component along the
  // rotation axis has no dynamics and no input (eigenvalue 0, uncontrollable, weighted by Q), so
  // no stabilising CARE solution exists — a genuine failure, independent of solver tolerances.
  const SdreController& failing = good;
  dynamics::PlantState s180 = s;
  s180.q_CI = math::QuaternionMultiply(Vector4d(1.0, 0.0, 0.0, 0.0), s.q_DI);
  const ControlStep alone = failing.Compute(1.0, s180);
  EXPECT_NE(alone.care_status, riccati::CareStatus::kSuccess)
      << "residual " << alone.care_relative_residual << ", max Re λ "
      << alone.care_max_closed_loop_real_part;
  std::printf("180° error: CARE status '%s'\n", riccati::ToString(alone.care_status));
  EXPECT_FALSE(alone.gain_valid);
  EXPECT_TRUE(alone.u.allFinite());
  EXPECT_LT((alone.u - alone.u_ff).norm(), kRoundOff) << "feedforward only";
  EXPECT_TRUE(alone.command.F_C.allFinite() && alone.command.tau_w_C.allFinite());

  const ControlStep reused = failing.Compute(1.0, s180, &previous);
  EXPECT_TRUE(reused.gain_valid);
  EXPECT_TRUE(reused.gain_from_previous);
  EXPECT_EQ(reused.gain, previous.gain);
  const SdcModel sdc = failing.Factorise(1.0, s180);
  EXPECT_LT((reused.u - (reused.u_ff + failing.PhysicalInput(sdc, -(previous.gain * reused.x))))
                .norm(),
            kRoundOff);
  // The reused gain carries over a second failure.
  const ControlStep again = failing.Compute(1.1, s180, &reused);
  EXPECT_TRUE(again.gain_from_previous);
  EXPECT_EQ(again.gain, previous.gain);
}

TEST(SdreController, NonFiniteStateGivesZeroCommandNotNan) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  dynamics::PlantState s = NominalInitialState(plant);
  s.r_CD_O.x() = std::numeric_limits<double>::quiet_NaN();
  const SdreController controller(model, DefaultSdreSettings(model));
  const ControlStep step = controller.Compute(0.0, s);
  EXPECT_TRUE(step.input_non_finite);
  EXPECT_TRUE(step.command.F_C.allFinite());
  EXPECT_TRUE(step.command.tau_w_C.allFinite());
  EXPECT_EQ(step.command.F_C, Vector3d::Zero());
}

TEST(SdreController, MisalignmentCompensation) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  const dynamics::PlantState s = NominalInitialState(plant);
  SdreSettings settings = DefaultSdreSettings(model);
  settings.hold_period = 0.0;  // F_C = R_CO(t)·F_O at the sample itself
  settings.assumed_thrust_offset_C = Vector3d(0.001, -0.003, 0.002);  // believed ≠ true
  const SdreController controller(model, settings);
  const ControlStep step = controller.Compute(0.0, s);
  const RelativeKinematics k = controller.Kinematics(0.0, s);
  EXPECT_LT((step.command.F_C - k.R_OC.transpose() * step.u.segment<3>(kInputForce)).norm(),
            kRoundOff * 100.0);
  const Vector3d expected = step.u.segment<3>(kInputTorque) +
                            settings.assumed_thrust_offset_C.cross(step.command.F_C);
  EXPECT_LT((step.command.tau_w_C - expected).norm(), kRoundOff) << step.command.tau_w_C;
  EXPECT_EQ(DefaultSdreSettings(model).assumed_thrust_offset_C, model.chaser.thrust_offset_C);
}

TEST(SdreController, BadWeightsAreConfigErrors) {
  const dynamics::PlantModel model = NominalPlantModel();
  SdreSettings settings = DefaultSdreSettings(model);
  settings.R(3, 3) = -1.0;
  try {
    const SdreController controller(model, settings);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos) << e.what();
  }
  settings = DefaultSdreSettings(model);
  settings.Q(0, 1) = 1.0;
  EXPECT_THROW(SdreController(model, settings), ConfigError);
}

TEST(SdreController, DefaultWeights) {
  const Matrix6d R = DefaultControlWeight();
  EXPECT_EQ(R(0, 0), kDefaultWheelTorqueWeight);
  EXPECT_EQ(R(5, 5), kDefaultThrustWeight);
  EXPECT_EQ((R - Matrix6d(R.diagonal().asDiagonal())).norm(), 0.0);
  EXPECT_EQ(SdreSettings{}.R, R);
}

TEST(SdreController, FactorisationAllocatesNothing) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  const dynamics::PlantState s = NominalInitialState(plant);
  const SdreController controller(model, DefaultSdreSettings(model));
  double sink = 0.0;
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) {
    const SdcModel m = controller.Factorise(0.1 * i, s);
    sink += controller.Feedforward(m).norm() + controller.RelativeState(0.1 * i, s).norm();
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0) << "heap allocations in Factorise/Feedforward/RelativeState";
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace tumbledock::control
