// The SDC factorisation against the truth plant: A(x)·x + B(x)·u + d(x,t) must equal the rate
// of the controller's state obtained from dynamics::Plant::Derivative alone (finite differences
// along the plant's derivative, no formula shared with the factorisation), and the exactly
// factorised pieces must reproduce their direct formulas to round-off.
#include "control/sdc_factorisation.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "control/sdre_controller.h"
#include "dynamics/relative_translation.h"
#include "math/rotation.h"
#include "support/controller_oracles.h"
#include "support/eigen_oracles.h"
#include "support/nominal_case.h"
#include "support/random_states.h"

namespace tumbledock::control {
namespace {

using test_support::NominalPlantModel;
using test_support::RandomInertia;
using test_support::RandomPlantState;
using test_support::RateOfRelativeState;
using test_support::Uniform;
using test_support::UniformVector;

// 8th-order central difference with h = 0.02 s: truncation (|ω|·h)⁸/630 with |ω| ≲ 1.5 rad/s is
// < 1e-17 and round-off ε·|x|/h ≈ 2e-16·300/0.02 ≈ 3e-12 absolute on the ρ rows (|ρ̇| ~ 1): the
// model must agree to well within 1e-9 of each block's size (observed ≈ 1e-12).
constexpr double kFdStep = 0.02;
constexpr double kSdcRelativeTolerance = 1e-9;
// Floors of the block sizes (relative comparisons never against an exact zero):
// q̇ [1/s], ω̇ [rad/s²], ρ̇ [m/s], ρ̈ [m/s²] — far below any value the approach produces.
constexpr std::array<double, 4> kBlockFloor = {1e-3, 1e-3, 1e-2, 1e-3};
constexpr std::array<const char*, 4> kBlockName = {"q_v", "w_CD_C", "r_pts_O", "v_pts_O"};
// Products of a few 3×3 matrices of unit-scale numbers: a few ulps of the result's size.
constexpr double kRoundOff = 1e-13;
// Differential gravity: the reference is evaluated in long double (64-bit mantissa) to absorb
// the cancellation μR/|R|³ − μ(R+r)/|R+r|³ (≈ 8 m/s² each, difference ≈ 1e-4 m/s²).
constexpr double kGravityRelativeTolerance = 1e-12;
// Controllability: rank of [B, A·B] (a sub-matrix of the controllability matrix) counts
// singular values above this fraction of the largest (the smallest observed is ≈ 1e-2).
constexpr double kRankThreshold = 1e-8;

dynamics::PlantModel RandomModel(std::mt19937_64& rng) {
  dynamics::PlantModel m = NominalPlantModel();
  m.chaser.mass = Uniform(rng, 20.0, 100.0);
  m.chaser.inertia_C = RandomInertia(rng, 1.0, 4.0);  // general axes: tests every product
  m.chaser.grip_C = UniformVector(rng, 1.5);
  m.chaser.thrust_offset_C = UniformVector(rng, 0.01);
  m.debris.inertia_D = RandomInertia(rng, 0.5, 3.0);   // not spherical: ẇ_DI ≠ 0
  m.debris.grip_D = UniformVector(rng, 1.5);
  return m;
}

dynamics::ActuatorCommand RandomCommand(std::mt19937_64& rng) {
  dynamics::ActuatorCommand c;
  c.tau_w_C = UniformVector(rng, 0.2);
  c.F_C = UniformVector(rng, 10.0);
  return c;
}

/// Largest relative block error between the model rate and the plant rate; fills `report`.
double CompareRates(const Vector12d& model, const Vector12d& truth, std::string* report) {
  double worst = 0.0;
  for (int b = 0; b < 4; ++b) {
    const Vector3d m = model.segment<3>(3 * b);
    const Vector3d t = truth.segment<3>(3 * b);
    const double rel = (m - t).norm() / std::max(t.norm(), kBlockFloor[b]);
    if (rel > worst) worst = rel;
    if (rel > kSdcRelativeTolerance) {
      *report += std::string(kBlockName[b]) + ": model [" + std::to_string(m.x()) + ", " +
                 std::to_string(m.y()) + ", " + std::to_string(m.z()) + "] plant [" +
                 std::to_string(t.x()) + ", " + std::to_string(t.y()) + ", " +
                 std::to_string(t.z()) + "] rel " + std::to_string(rel) + "\n";
    }
  }
  return worst;
}

TEST(SdcFactorisation, ReproducesThePlantOnRandomStatesAndCommands) {
  std::mt19937_64 rng(20240611);
  constexpr int kCases = 200;
  double worst = 0.0;
  int flipped = 0;
  for (int i = 0; i < kCases; ++i) {
    const dynamics::PlantModel model = RandomModel(rng);
    const dynamics::Plant plant(model);
    SdreSettings settings = DefaultSdreSettings(model);  // d̂ = d: the model is exact
    const SdreController controller(model, settings);
    const dynamics::PlantState state = RandomPlantState(rng);
    const double t = Uniform(rng, 0.0, 6000.0);
    const dynamics::ActuatorCommand command = RandomCommand(rng);

    const Vector4d q_raw =
        math::QuaternionMultiply(state.q_CI, math::QuaternionInverse(state.q_DI));
    if (std::abs(q_raw(3)) < 0.05) continue;  // the q4 ≥ 0 sign choice would flip mid-stencil
    if (q_raw(3) < 0.0) ++flipped;

    const SdcModel sdc = controller.Factorise(t, state);
    const Vector6d u = test_support::InputOf(controller, t, state, command);
    const Vector12d model_rate = sdc.A * sdc.x + sdc.B * u + sdc.d;
    const Vector12d truth_rate = RateOfRelativeState(controller, plant, t, state, command, kFdStep);
    std::string report;
    const double rel = CompareRates(model_rate, truth_rate, &report);
    worst = std::max(worst, rel);
    EXPECT_LE(rel, kSdcRelativeTolerance) << "case " << i << " t = " << t << "\n" << report;
    EXPECT_LT((sdc.x - controller.RelativeState(t, state)).norm(), kRoundOff);
  }
  EXPECT_GT(flipped, 10) << "the q4 < 0 branch must be exercised";
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("SDC vs plant: worst relative block error %.3e over %d cases\n", worst, kCases);
}

TEST(SdcFactorisation, NominalCaseAlongTheInitialStateAndAtCapture) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  const SdreController controller(model, DefaultSdreSettings(model));
  dynamics::PlantState state = test_support::NominalInitialState(plant);
  const dynamics::ActuatorCommand command{Vector3d(0.01, -0.02, 0.03), Vector3d(1.0, 2.0, -3.0)};
  for (double t : {0.0, 1234.5}) {
    const SdcModel sdc = controller.Factorise(t, state);
    const Vector6d u = test_support::InputOf(controller, t, state, command);
    const Vector12d model_rate = sdc.A * sdc.x + sdc.B * u + sdc.d;
    const Vector12d truth_rate = RateOfRelativeState(controller, plant, t, state, command, kFdStep);
    std::string report;
    EXPECT_LE(CompareRates(model_rate, truth_rate, &report), kSdcRelativeTolerance) << report;
  }
  // At x = 0 the chaser turns with the debris and the grip points coincide.
  const dynamics::OrbitState orbit = plant.orbit().StateAt(100.0);
  state = PlantStateFromRelative(orbit, Vector12d::Zero(), state, model.chaser.grip_C,
                                 model.debris.grip_D);
  const SdcModel sdc = controller.Factorise(100.0, state);
  EXPECT_LT(sdc.x.norm(), kRoundOff) << sdc.x.transpose();
  const Vector6d u = test_support::InputOf(controller, 100.0, state, command);
  const Vector12d truth_rate = RateOfRelativeState(controller, plant, 100.0, state, command,
                                                   kFdStep);
  std::string report;
  EXPECT_LE(CompareRates(sdc.B * u + sdc.d, truth_rate, &report), kSdcRelativeTolerance)
      << report;
}

TEST(SdcFactorisation, RelativeStateRoundTrip) {
  std::mt19937_64 rng(7);
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  for (int i = 0; i < 100; ++i) {
    const dynamics::PlantState reference = RandomPlantState(rng);
    const double t = Uniform(rng, 0.0, 6000.0);
    const dynamics::OrbitState orbit = plant.orbit().StateAt(t);
    Vector12d x;
    x.segment<3>(kStateQ) = test_support::RandomUnitQuaternion(rng).head<3>() * 0.9;
    x.segment<3>(kStateW) = UniformVector(rng, 0.5);
    x.segment<3>(kStateR) = UniformVector(rng, 100.0);
    x.segment<3>(kStateV) = UniformVector(rng, 2.0);
    const dynamics::PlantState s =
        PlantStateFromRelative(orbit, x, reference, model.chaser.grip_C, model.debris.grip_D);
    const Vector12d back = PackRelativeState(
        ComputeRelativeKinematics(orbit, s, model.chaser.grip_C, model.debris.grip_D));
    EXPECT_LT((back - x).norm(), kRoundOff * (1.0 + x.norm())) << back.transpose() << "\n"
                                                               << x.transpose();
    // The docking points agree with the plant's own definition.
    const dynamics::DockingPoints pts = plant.DockingPointsAt(t, s);
    EXPECT_LT((pts.r_pts_O - x.segment<3>(kStateR)).norm(), kRoundOff * 100.0);
    EXPECT_LT((pts.v_pts_O - x.segment<3>(kStateV)).norm(), kRoundOff * 10.0);
  }
}

// The exactly factorised pieces against their direct formulas.
TEST(SdcFactorisation, KinematicsBlockIsTheQuaternionRate) {
  std::mt19937_64 rng(11);
  const dynamics::PlantModel model = NominalPlantModel();
  const SdreController controller(model, DefaultSdreSettings(model));
  for (int i = 0; i < 100; ++i) {
    const dynamics::PlantState s = RandomPlantState(rng);
    const double t = Uniform(rng, 0.0, 6000.0);
    const SdcModel sdc = controller.Factorise(t, s);
    const RelativeKinematics k = controller.Kinematics(t, s);
    const Vector3d direct = math::QuaternionRate(k.q_CD, k.w_CD_C).head<3>();
    const Vector3d factorised = (sdc.A * sdc.x).segment<3>(kStateQ);
    EXPECT_LT((factorised - direct).norm(), kRoundOff * std::max(1.0, direct.norm()))
        << factorised.transpose() << " vs " << direct.transpose();
    EXPECT_LT(sdc.d.segment<3>(kStateQ).norm(), kRoundOff);  // nothing exogenous
    EXPECT_LT(sdc.d.segment<3>(kStateR).norm(), kRoundOff);
    EXPECT_LT(((sdc.A * sdc.x).segment<3>(kStateR) - k.v_pts_O).norm(), kRoundOff);
  }
}

TEST(SdcFactorisation, RotationRowsMatchEulerEquationsDirectly) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 100; ++i) {
    const dynamics::PlantModel model = RandomModel(rng);
    const SdreController controller(model, DefaultSdreSettings(model));
    const dynamics::PlantState s = RandomPlantState(rng);
    const double t = Uniform(rng, 0.0, 6000.0);
    const Vector3d tau = UniformVector(rng, 0.2);
    const SdcModel sdc = controller.Factorise(t, s);
    const RelativeKinematics k = controller.Kinematics(t, s);
    // Direct: dω/dt = ẇ_CI_C + ω × (R_CD·w_DI_D) − R_CD·ẇ_DI_D, unexpanded.
    const Matrix3d& I_C = model.chaser.inertia_C;
    const Matrix3d& I_D = model.debris.inertia_D;
    const Vector3d dw_CI = I_C.inverse() * (-s.w_CI_C.cross(I_C * s.w_CI_C + s.h_w_C) - tau);
    const Vector3d dw_DI = I_D.inverse() * (-s.w_DI_D.cross(I_D * s.w_DI_D));
    const Vector3d direct = dw_CI + k.w_CD_C.cross(k.R_CD * s.w_DI_D) - k.R_CD * dw_DI;
    Vector6d u = Vector6d::Zero();
    u.segment<3>(kInputTorque) = tau;
    const Vector3d factorised = (sdc.A * sdc.x + sdc.B * u + sdc.d).segment<3>(kStateW);
    EXPECT_LT((factorised - direct).norm(), kRoundOff * std::max(1.0, direct.norm()))
        << factorised.transpose() << " vs " << direct.transpose();
  }
}

TEST(SdcFactorisation, GravitySdcTimesRIsTheDifferentialGravity) {
  std::mt19937_64 rng(17);
  const double Rd = kEarthRadius + 750.0e3;
  for (int i = 0; i < 200; ++i) {
    // From 1 cm to 10 km, so that both the near-zero and the large-offset regimes are checked.
    const double scale = std::pow(10.0, Uniform(rng, -2.0, 4.0));
    const Vector3d r = UniformVector(rng, scale);
    const Vector3d g = DifferentialGravitySdc(Rd, r, kEarthMu) * r;
    // Direct formula in long double.
    using LD = long double;
    const LD mu = kEarthMu;
    const LD R = Rd;
    const LD px = R + r.x(), py = r.y(), pz = r.z();
    const LD n = std::sqrt(px * px + py * py + pz * pz);
    const LD n3 = n * n * n;
    const Vector3d direct(static_cast<double>(mu / (R * R) - mu * px / n3),
                          static_cast<double>(-mu * py / n3), static_cast<double>(-mu * pz / n3));
    // The long-double reference itself loses ε_ld·μ/R² to the cancellation (≈ 1e-18 m/s²).
    const double reference_error = 16.0 * LDBL_EPSILON * kEarthMu / (Rd * Rd);
    EXPECT_LT((g - direct).norm(), kGravityRelativeTolerance * direct.norm() + reference_error)
        << "r = " << r.transpose() << " sdc " << g.transpose() << " direct "
        << direct.transpose();
    const double floor = kEarthMu / (Rd * Rd * Rd) * 1e-2;  // ≈ the gravity gradient of 1 cm
    // And against the plant's own (cancellation-free) formula with a non-rotating frame.
    dynamics::OrbitState still;
    still.radius = Rd;
    const Vector3d plant_g = dynamics::RelativeAcceleration_O(still, r, Vector3d::Zero(),
                                                              Vector3d::Zero(), 1.0, kEarthMu);
    EXPECT_LT((g - plant_g).norm(), kGravityRelativeTolerance * std::max(direct.norm(), floor))
        << "r = " << r.transpose() << " sdc " << g.transpose() << " plant "
        << plant_g.transpose();
  }
}

TEST(SdcFactorisation, AtTheOriginGravityIsTheTidalTensor) {
  // G(0) = μ/R³·diag(2, −1, −1): the linearisation the paper's 3ω² term approximates.
  const double Rd = kEarthRadius + 750.0e3;
  const double n2 = kEarthMu / (Rd * Rd * Rd);
  const Matrix3d G = DifferentialGravitySdc(Rd, Vector3d::Zero(), kEarthMu);
  const Matrix3d expected = n2 * Vector3d(2.0, -1.0, -1.0).asDiagonal().toDenseMatrix();
  EXPECT_LT((G - expected).norm(), kRoundOff * n2) << G;
}

TEST(SdcFactorisation, ControllableAlongNominalLikeStates) {
  std::mt19937_64 rng(19);
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  for (const bool coupled : {true, false}) {
    SdreSettings settings = DefaultSdreSettings(model);
    settings.coupled_input = coupled;
    const SdreController controller(model, settings);
    double worst_ratio = 1.0;
    double worst_pbh = 1.0;
    for (int i = 0; i < 100; ++i) {
      // Nominal-like: the nominal debris, attitude errors up to 150°, rates, distances as in the
      // approach, wheels within 1 N·m·s.
      dynamics::PlantState s = test_support::NominalInitialState(plant);
      const double t = Uniform(rng, 0.0, 1000.0);
      const dynamics::OrbitState orbit = plant.orbit().StateAt(t);
      Vector12d x;
      const Vector3d axis = UniformVector(rng, 1.0).normalized();
      x.segment<3>(kStateQ) = std::sin(0.5 * Uniform(rng, 0.0, 150.0 * kDegToRad)) * axis;
      x.segment<3>(kStateW) = UniformVector(rng, 0.5);
      x.segment<3>(kStateR) = UniformVector(rng, 120.0);
      x.segment<3>(kStateV) = UniformVector(rng, 2.0);
      s.h_w_C = UniformVector(rng, 0.5);
      s = PlantStateFromRelative(orbit, x, s, model.chaser.grip_C, model.debris.grip_D);
      const SdcModel sdc = controller.Factorise(t, s);
      Eigen::Matrix<double, 12, 12> C;
      C << sdc.B, sdc.A * sdc.B;
      const Eigen::JacobiSVD<Eigen::Matrix<double, 12, 12>> svd(C);
      const double ratio = svd.singularValues()(11) / svd.singularValues()(0);
      worst_ratio = std::min(worst_ratio, ratio);
      EXPECT_GT(ratio, kRankThreshold) << "rank [B AB] < 12 at x = " << x.transpose()
                                       << "\nsingular values " << svd.singularValues().transpose();
      // PBH: rank [A − λI, B] = 12 for every eigenvalue λ of A.
      // Eigen::EigenSolver<Matrix12d>(sdc.A), compiled once (support/eigen_oracles.h).
      const Eigen::Matrix<std::complex<double>, 12, 1> eigenvalues =
          test_support::GeneralEigenvalues<12>(sdc.A, /*compute_eigenvectors=*/true);
      for (int j = 0; j < 12; ++j) {
        Eigen::Matrix<std::complex<double>, 12, 18> pbh;
        pbh << sdc.A.cast<std::complex<double>>() -
                   eigenvalues(j) * Matrix12d::Identity().cast<std::complex<double>>(),
            sdc.B.cast<std::complex<double>>();
        const Eigen::JacobiSVD<Eigen::Matrix<std::complex<double>, 12, 18>> psvd(pbh);
        const double pr = psvd.singularValues()(11) / psvd.singularValues()(0);
        worst_pbh = std::min(worst_pbh, pr);
        EXPECT_GT(pr, kRankThreshold) << "PBH fails at λ = " << eigenvalues(j);
      }
    }
    std::printf("controllability (coupled=%d): min σ12/σ1 of [B AB] %.3e, min PBH ratio %.3e\n",
                coupled ? 1 : 0, worst_ratio, worst_pbh);
  }
}

TEST(SdcFactorisation, UncoupledInputDropsOnlyTheTorqueToGripBlock) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  SdreSettings settings = DefaultSdreSettings(model);
  const SdreController coupled(model, settings);
  settings.coupled_input = false;
  const SdreController uncoupled(model, settings);
  dynamics::PlantState s = test_support::NominalInitialState(plant);
  std::mt19937_64 rng(3);
  s.q_CI = test_support::RandomUnitQuaternion(rng);
  const SdcModel a = coupled.Factorise(10.0, s);
  const SdcModel b = uncoupled.Factorise(10.0, s);
  EXPECT_LT((a.A - b.A).norm(), kRoundOff);
  EXPECT_LT((a.d - b.d).norm(), kRoundOff);
  Matrix12x6d diff = a.B - b.B;
  const RelativeKinematics k = coupled.Kinematics(10.0, s);
  const Matrix3d expected = k.R_OC * math::Skew(model.chaser.grip_C) / 2.2;
  EXPECT_LT((diff.block<3, 3>(kStateV, kInputTorque) - expected).norm(), kRoundOff);
  diff.block<3, 3>(kStateV, kInputTorque).setZero();
  EXPECT_LT(diff.norm(), kRoundOff);
}

}  // namespace
}  // namespace tumbledock::control
