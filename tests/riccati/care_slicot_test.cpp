/// The CARE solvers against SLICOT (SB02OD, independent generalised-Schur implementation) on
/// SDRE-shaped 12×6 instances: random tumbling ones and near-equilibrium ones with repeated
/// eigenvalues.
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "care_checks.h"
#include "riccati/care.h"
#include "sdre_instances.h"
#include "slicot_oracle.h"

namespace tumbledock::riccati {
namespace {

using testing::CareInstance;
using testing::ExpectStabilisingSolution;

/// Random tumbling instances (the issue asks for ≥ 100).
constexpr int kRandomInstances = 120;
/// Instances with the project's default weights (R̃ ∈ [120, 200], R_F = 100).
constexpr int kProjectWeightInstances = 40;
/// ‖R(P)‖/‖Q‖ of the correctly rounded P is ≈ ε·(2‖A‖‖P‖ + ‖G‖‖P‖²)/‖Q‖; with
/// ‖P‖ ≈ 1e4–1e5 that is 1e-11–1e-9 (SB02OD's own residual is printed): allow 1e-9.
constexpr double kProjectWeightRelativeResidual = 1e-9;
/// Near-equilibrium instances (the issue asks for ≥ 20).
constexpr int kNearEquilibriumInstances = 24;
constexpr std::uint64_t kSeed = 20240611;
/// SB02OD and SB02MD agree with each other on the documented example to rounding.
constexpr double kExampleTolerance = 1e-12;

/// Largest SB02OD residual seen, for the record (the oracle's own accuracy).
double g_worst_oracle_residual = 0.0;

Eigen::Matrix<double, 12, 12> SlicotSolution(testing::SlicotCare& slicot, const CareInstance& c) {
  const testing::SlicotResult& oracle = slicot.SolveSb02od(c.A, c.B, c.Q, c.R);
  EXPECT_EQ(oracle.info, 0) << "SB02OD failed";
  const Eigen::Matrix<double, 12, 12> X = oracle.X;
  g_worst_oracle_residual = std::max(
      g_worst_oracle_residual, testing::IndependentResidual<12, 6>(c.A, c.B, c.Q, c.R, X));
  return X;
}

/// Worst values over a family of instances, printed once so the accuracy is on record.
struct Worst {
  double difference = 0.0;
  double residual = 0.0;
  int max_iterations = 0;
  int fell_back = 0;
  void Add(const CareResult<12>& result, const Eigen::Matrix<double, 12, 12>& P_oracle) {
    difference = std::max(difference, (result.P - P_oracle).norm() / P_oracle.norm());
    residual = std::max(residual, result.relative_residual);
    max_iterations = std::max(max_iterations, result.iterations);
    fell_back += result.fell_back ? 1 : 0;
  }
  void Print(const char* what) const {
    std::printf("%-40s max |P-P_sb02od|/|P_sb02od| = %.2e, max residual = %.2e, "
                "max iterations = %d, fell back = %d\n",
                what, difference, residual, max_iterations, fell_back);
  }
};

/// The three entry points on one instance, each checked against the oracle; the worst values
/// are kept per method. Returns SolveCare's result (which method it took depends on the family).
struct AllMethods {
  Worst schur;
  Worst doubling;
  Worst care;
  CareResult<12> Check(const std::string& tag, const CareInstance& c,
                       const Eigen::Matrix<double, 12, 12>& P_oracle,
                       double max_residual = testing::kMaxRelativeResidual) {
    const CareResult<12> r_schur = SolveCareSchur<12, 6>(c.A, c.B, c.Q, c.R);
    ExpectStabilisingSolution<12, 6>("Schur" + tag, c.A, c.B, c.Q, c.R, r_schur, P_oracle,
                                     testing::kOracleRelativeDifference, max_residual);
    const CareResult<12> r_doubling = SolveCareDoubling<12, 6>(c.A, c.B, c.Q, c.R);
    ExpectStabilisingSolution<12, 6>("Doubling" + tag, c.A, c.B, c.Q, c.R, r_doubling,
                                     P_oracle, testing::kOracleRelativeDifference, max_residual);
    const CareResult<12> r_care = SolveCare<12, 6>(c.A, c.B, c.Q, c.R);
    ExpectStabilisingSolution<12, 6>("SolveCare" + tag, c.A, c.B, c.Q, c.R, r_care, P_oracle,
                                     testing::kOracleRelativeDifference, max_residual);
    schur.Add(r_schur, P_oracle);
    doubling.Add(r_doubling, P_oracle);
    care.Add(r_care, P_oracle);
    return r_care;
  }
  void Print(const std::string& family) const {
    schur.Print((family + ": SolveCareSchur").c_str());
    doubling.Print((family + ": SolveCareDoubling").c_str());
    care.Print((family + ": SolveCare").c_str());
  }
};

TEST(CareSlicot, OracleReproducesSb02mdDocumentedExample) {
  testing::SlicotCare slicot(2, 1);
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, 0.0, 0.0;
  Eigen::MatrixXd B(2, 1);
  B << 0.0, 1.0;
  Eigen::MatrixXd Q(2, 2);
  Q << 1.0, 0.0, 0.0, 2.0;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  Eigen::MatrixXd X(2, 2);
  X << 2.0, 1.0, 1.0, 2.0;
  const testing::SlicotResult md = slicot.SolveSb02md(A, B, Q, R);
  ASSERT_EQ(md.info, 0);
  EXPECT_LE((md.X - X).norm(), kExampleTolerance) << md.X;
  const testing::SlicotResult od = slicot.SolveSb02od(A, B, Q, R);
  ASSERT_EQ(od.info, 0);
  EXPECT_LE((od.X - X).norm(), kExampleTolerance) << od.X;
}

TEST(CareSlicot, RandomSdreInstances) {
  testing::SlicotCare slicot(12, 6);
  AllMethods methods;
  for (int index = 0; index < kRandomInstances; ++index) {
    const CareInstance c = testing::MakeSdreInstance(kSeed, index);
    const Eigen::Matrix<double, 12, 12> P_oracle = SlicotSolution(slicot, c);
    const CareResult<12> r_care =
        methods.Check(" random instance " + std::to_string(index), c, P_oracle);
    EXPECT_EQ(r_care.method, CareMethod::kDoubling);
  }
  std::printf("random: SB02OD max residual = %.2e\n", g_worst_oracle_residual);
  methods.Print("random");
}

TEST(CareSlicot, NearEquilibriumInstancesWithRepeatedEigenvalues) {
  testing::SlicotCare slicot(12, 6);
  AllMethods methods;
  const double perturbations[] = {0.0, 1e-12, 1e-9, 1e-6};
  for (int index = 0; index < kNearEquilibriumInstances; ++index) {
    const double perturbation = perturbations[index % 4];
    const bool coupled = (index / 4) % 2 == 0;
    const bool orbital = (index / 8) % 2 == 0;
    const CareInstance c =
        testing::MakeNearEquilibriumInstance(kSeed, index, perturbation, coupled, orbital);
    const Eigen::Matrix<double, 12, 12> P_oracle = SlicotSolution(slicot, c);
    const std::string tag = " near-equilibrium instance " + std::to_string(index) +
                            " (perturbation " + std::to_string(perturbation) + ", coupled " +
                            std::to_string(coupled) + ", orbital " + std::to_string(orbital) + ")";
    const CareResult<12> r_care = methods.Check(tag, c, P_oracle);
    EXPECT_EQ(r_care.method, coupled ? CareMethod::kDoubling : CareMethod::kBlockSplit);
  }
  std::printf("near equilibrium: SB02OD max residual (all so far) = %.2e\n",
              g_worst_oracle_residual);
  methods.Print("near equilibrium");
}

TEST(CareSlicot, ProjectWeightsLargeP) {
  // R_F = 100 (src/control/sdre_weights.h): ‖P‖ up to ≈ 1e5. Agreement with SB02OD and a
  // rounding-level normalized residual are asserted; the relative residual is reported.
  testing::SlicotCare slicot(12, 6);
  AllMethods methods;
  double worst_oracle = 0.0;
  for (int index = 0; index < kProjectWeightInstances; ++index) {
    CareInstance c = testing::MakeSdreInstance(kSeed + 1, index, 100.0, 100.0);
    const double r_torque = 120.0 + 80.0 * index / kProjectWeightInstances;
    c.R.diagonal().head<3>().setConstant(r_torque);
    const Eigen::Matrix<double, 12, 12> P_oracle = SlicotSolution(slicot, c);
    worst_oracle = std::max(
        worst_oracle, testing::IndependentResidual<12, 6>(c.A, c.B, c.Q, c.R, P_oracle));
    methods.Check(" project-weight instance " + std::to_string(index), c, P_oracle,
                  kProjectWeightRelativeResidual);
  }
  std::printf("R_F = 100: SB02OD max relative residual = %.2e\n", worst_oracle);
  methods.Print("R_F = 100");
}

TEST(CareSlicot, Sb02mdAgreesWithSb02odOnRandomInstances) {
  // Sanity of the oracle itself: the two SLICOT routines agree (SB02MD with scaling).
  testing::SlicotCare slicot(12, 6);
  for (int index = 0; index < 10; ++index) {
    const CareInstance c = testing::MakeSdreInstance(kSeed, index);
    const Eigen::MatrixXd od = slicot.SolveSb02od(c.A, c.B, c.Q, c.R).X;
    const testing::SlicotResult& md = slicot.SolveSb02md(c.A, c.B, c.Q, c.R);
    ASSERT_EQ(md.info, 0);
    EXPECT_LE((md.X - od).norm() / od.norm(), testing::kOracleRelativeDifference)
        << "instance " << index;
  }
}

}  // namespace
}  // namespace tumbledock::riccati
