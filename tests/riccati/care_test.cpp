/// Closed forms, invalid and unstabilisable inputs, block splitting and fallback of the CARE
/// solvers (SLICOT comparisons are in care_slicot_test.cpp).
#include "riccati/care.h"
#include "riccati/care_internal.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "care_checks.h"
#include "sdre_instances.h"

namespace tumbledock::riccati {
namespace {

using testing::ExpectStabilisingSolution;
using Matrix1d = Eigen::Matrix<double, 1, 1>;
using Matrix2d = Eigen::Matrix2d;
using Matrix2x1d = Eigen::Matrix<double, 2, 1>;

/// Closed-form references are exact up to a few roundings; the solvers are backward stable
/// and these problems are well conditioned.
constexpr double kClosedFormTolerance = 1e-12;
/// "Quickly" for an unstabilisable input: one failed fast path plus one 2n×2n Schur form,
/// microseconds in practice; 50 ms leaves room for a loaded CI machine.
constexpr double kMaxUnstabilisableSeconds = 0.05;

enum class Solver { kSchur, kDoubling, kCare };

std::string Name(Solver solver) {
  switch (solver) {
    case Solver::kSchur:
      return "SolveCareSchur";
    case Solver::kDoubling:
      return "SolveCareDoubling";
    case Solver::kCare:
      return "SolveCare";
  }
  return "?";
}

template <int N, int M>
CareResult<N> Solve(Solver solver, const Eigen::Matrix<double, N, N>& A,
                    const Eigen::Matrix<double, N, M>& B, const Eigen::Matrix<double, N, N>& Q,
                    const Eigen::Matrix<double, M, M>& R, const CareOptions& options = {}) {
  switch (solver) {
    case Solver::kSchur:
      return SolveCareSchur<N, M>(A, B, Q, R, options);
    case Solver::kDoubling:
      return SolveCareDoubling<N, M>(A, B, Q, R, options);
    case Solver::kCare:
      return SolveCare<N, M>(A, B, Q, R, options);
  }
  return {};
}

constexpr Solver kAllSolvers[] = {Solver::kSchur, Solver::kDoubling, Solver::kCare};

TEST(CareClosedForm, ScalarMatchesFormula) {
  // P = (a + √(a² + b²q/r))·r/b² for a of either sign.
  const double cases[][4] = {{-1.0, 1.0, 1.0, 1.0}, {0.0, 1.0, 1.0, 1.0}, {2.0, 0.5, 3.0, 0.7},
                             {-3.0, 2.0, 0.1, 10.0}, {1e-3, 1e-2, 1.0, 200.0},
                             {5.0, 1.0, 0.5, 1.0}};
  for (const auto& c : cases) {
    const double a = c[0];
    const double b = c[1];
    const double q = c[2];
    const double r = c[3];
    const double p = (a + std::sqrt(a * a + b * b * q / r)) * r / (b * b);
    const Matrix1d A = Matrix1d::Constant(a);
    const Matrix1d B = Matrix1d::Constant(b);
    const Matrix1d Q = Matrix1d::Constant(q);
    const Matrix1d R = Matrix1d::Constant(r);
    for (const Solver solver : kAllSolvers) {
      const CareResult<1> result = Solve<1, 1>(solver, A, B, Q, R);
      ExpectStabilisingSolution<1, 1>(
          Name(solver) + " a=" + std::to_string(a) + " b=" + std::to_string(b), A, B, Q, R,
          result, Matrix1d::Constant(p), kClosedFormTolerance);
      // Closed loop a − b²p/r = −√(a² + b²q/r).
      EXPECT_NEAR(result.max_closed_loop_real_part, -std::sqrt(a * a + b * b * q / r),
                  kClosedFormTolerance * (std::abs(a) + 1.0));
    }
  }
}

TEST(CareClosedForm, ScalarWithZeroQAndUnstableA) {
  // q = 0, a > 0: the stabilising solution is p = 2ar/b² (not p = 0); the residual floor
  // keeps the relative residual finite. (Q, A) is not detectable, so the doubling method
  // converges to the non-stabilising p = 0 (H_k ≡ 0); it must say so, and SolveCare must
  // fall back to the Schur method.
  const Matrix1d A = Matrix1d::Constant(0.8);
  const Matrix1d B = Matrix1d::Constant(2.0);
  const Matrix1d Q = Matrix1d::Zero();
  const Matrix1d R = Matrix1d::Constant(3.0);
  for (const Solver solver : {Solver::kSchur, Solver::kCare}) {
    SCOPED_TRACE(Name(solver));
    const CareResult<1> result = Solve<1, 1>(solver, A, B, Q, R);
    ASSERT_TRUE(result.ok()) << ToString(result.status) << ": " << result.detail;
    EXPECT_NEAR(result.P(0, 0), 2.0 * 0.8 * 3.0 / 4.0, kClosedFormTolerance);
    EXPECT_LE(result.relative_residual, testing::kMaxRelativeResidual);
    EXPECT_NEAR(result.max_closed_loop_real_part, -0.8, kClosedFormTolerance);
  }
  const CareResult<1> doubling = SolveCareDoubling<1, 1>(A, B, Q, R);
  EXPECT_EQ(doubling.status, CareStatus::kNotConverged) << doubling.detail;
  EXPECT_TRUE((SolveCare<1, 1>(A, B, Q, R).fell_back));
}

TEST(CareClosedForm, DoubleIntegrator) {
  // A = [0 1; 0 0], B = [0; 1], Q = I, R = 1: P = [√3 1; 1 √3].
  Matrix2d A;
  A << 0.0, 1.0, 0.0, 0.0;
  const Matrix2x1d B(0.0, 1.0);
  const Matrix2d Q = Matrix2d::Identity();
  const Matrix1d R = Matrix1d::Identity();
  Matrix2d P_exact;
  P_exact << std::sqrt(3.0), 1.0, 1.0, std::sqrt(3.0);
  for (const Solver solver : kAllSolvers) {
    const CareResult<2> result = Solve<2, 1>(solver, A, B, Q, R);
    ExpectStabilisingSolution<2, 1>(Name(solver), A, B, Q, R, result, P_exact,
                                    kClosedFormTolerance);
    // Closed-loop poles (−√3 ± i)/2.
    EXPECT_NEAR(result.max_closed_loop_real_part, -std::sqrt(3.0) / 2.0, kClosedFormTolerance);
  }
}

TEST(CareClosedForm, SlicotSb02mdDocumentedExample) {
  // SLICOT SB02MD example: A = [0 1; 0 0], G = B·R⁻¹·Bᵀ = [0 0; 0 1], Q = diag(1, 2):
  // X = [2 1; 1 2].
  Matrix2d A;
  A << 0.0, 1.0, 0.0, 0.0;
  const Matrix2x1d B(0.0, 1.0);
  Matrix2d Q;
  Q << 1.0, 0.0, 0.0, 2.0;
  const Matrix1d R = Matrix1d::Identity();
  Matrix2d X;
  X << 2.0, 1.0, 1.0, 2.0;
  for (const Solver solver : kAllSolvers) {
    const CareResult<2> result = Solve<2, 1>(solver, A, B, Q, R);
    ExpectStabilisingSolution<2, 1>(Name(solver), A, B, Q, R, result, X, kClosedFormTolerance);
  }
}

TEST(CareClosedForm, FixedShiftsGiveTheSameSolution) {
  // The doubling result must not depend on γ (only its iteration count does).
  Matrix2d A;
  A << 0.0, 1.0, 0.0, 0.0;
  const Matrix2x1d B(0.0, 1.0);
  const Matrix2d Q = Matrix2d::Identity();
  const Matrix1d R = Matrix1d::Identity();
  Matrix2d P_exact;
  P_exact << std::sqrt(3.0), 1.0, 1.0, std::sqrt(3.0);
  for (const double gamma : {0.01, 0.3, 1.0, 3.0, 100.0}) {
    CareOptions options;
    options.doubling_shift = gamma;
    options.max_doubling_iterations = 100;
    const CareResult<2> result = SolveCareDoubling<2, 1>(A, B, Q, R, options);
    ExpectStabilisingSolution<2, 1>("gamma " + std::to_string(gamma), A, B, Q, R, result,
                                    P_exact, kClosedFormTolerance);
    EXPECT_EQ(result.doubling_shift, gamma);
    EXPECT_GT(result.iterations, 0);
  }
}

TEST(CareInvalidInput, NonFiniteEntries) {
  Matrix2d A;
  A << 0.0, 1.0, 0.0, 0.0;
  const Matrix2x1d B(0.0, 1.0);
  const Matrix2d Q = Matrix2d::Identity();
  const Matrix1d R = Matrix1d::Identity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Solver solver : kAllSolvers) {
    SCOPED_TRACE(Name(solver));
    Matrix2d A_bad = A;
    A_bad(1, 0) = nan;
    EXPECT_EQ((Solve<2, 1>(solver, A_bad, B, Q, R).status), CareStatus::kInvalidInput);
    Matrix2d Q_bad = Q;
    Q_bad(0, 0) = inf;
    EXPECT_EQ((Solve<2, 1>(solver, A, B, Q_bad, R).status), CareStatus::kInvalidInput);
    Matrix2x1d B_bad = B;
    B_bad(0) = -inf;
    EXPECT_EQ((Solve<2, 1>(solver, A, B_bad, Q, R).status), CareStatus::kInvalidInput);
    EXPECT_EQ((Solve<2, 1>(solver, A, B, Q, Matrix1d::Constant(nan)).status),
              CareStatus::kInvalidInput);
  }
}

TEST(CareInvalidInput, RNotPositiveDefinite) {
  Matrix2d A;
  A << 0.0, 1.0, 0.0, 0.0;
  const Matrix2d B = Matrix2d::Identity();
  const Matrix2d Q = Matrix2d::Identity();
  Matrix2d R_indefinite;
  R_indefinite << 1.0, 2.0, 2.0, 1.0;
  Matrix2d R_asymmetric;
  R_asymmetric << 1.0, 0.5, 0.0, 1.0;
  for (const Solver solver : kAllSolvers) {
    SCOPED_TRACE(Name(solver));
    const CareResult<2> indefinite = Solve<2, 2>(solver, A, B, Q, R_indefinite);
    EXPECT_EQ(indefinite.status, CareStatus::kInvalidInput);
    EXPECT_NE(std::string(indefinite.detail).find("positive definite"), std::string::npos)
        << indefinite.detail;
    EXPECT_EQ((Solve<2, 2>(solver, A, B, Q, Matrix2d::Zero()).status), CareStatus::kInvalidInput);
    EXPECT_EQ((Solve<2, 2>(solver, A, B, Q, -Matrix2d::Identity()).status),
              CareStatus::kInvalidInput);
    EXPECT_EQ((Solve<2, 2>(solver, A, B, Q, R_asymmetric).status), CareStatus::kInvalidInput);
  }
}

TEST(CareUnstabilisable, UncontrollableUnstableModeIsReportedQuickly) {
  // Mode x₁' = x₁ is unstable and not reached by B: no stabilising solution exists.
  Matrix2d A;
  A << 1.0, 0.0, 0.0, -1.0;
  const Matrix2x1d B(0.0, 1.0);
  const Matrix2d Q = Matrix2d::Identity();
  const Matrix1d R = Matrix1d::Identity();
  for (const Solver solver : {Solver::kSchur, Solver::kCare}) {
    SCOPED_TRACE(Name(solver));
    const auto start = std::chrono::steady_clock::now();
    const CareResult<2> result = Solve<2, 1>(solver, A, B, Q, R);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(result.status, CareStatus::kNoStabilisingSolution)
        << ToString(result.status) << ": " << result.detail;
    EXPECT_LE(seconds, kMaxUnstabilisableSeconds);
  }
  // The fast path alone must fail (any non-success status), never claim success.
  const CareResult<2> doubling = SolveCareDoubling<2, 1>(A, B, Q, R);
  EXPECT_FALSE(doubling.ok()) << "P =\n" << doubling.P;
  const CareResult<2> care = SolveCare<2, 1>(A, B, Q, R);
  EXPECT_TRUE(care.fell_back);
}

TEST(CareUnstabilisable, UnstableModeWithZeroInput) {
  // B = 0 and A unstable: nothing can stabilise.
  const Matrix1d A = Matrix1d::Constant(0.5);
  const Matrix1d B = Matrix1d::Zero();
  const Matrix1d Q = Matrix1d::Identity();
  const Matrix1d R = Matrix1d::Identity();
  for (const Solver solver : {Solver::kSchur, Solver::kCare}) {
    SCOPED_TRACE(Name(solver));
    EXPECT_EQ((Solve<1, 1>(solver, A, B, Q, R).status), CareStatus::kNoStabilisingSolution);
  }
  EXPECT_FALSE((SolveCareDoubling<1, 1>(A, B, Q, R).ok()));
}

TEST(CareUnstabilisable, UndetectableOscillatorHasImaginaryAxisEigenvalues) {
  // A = [0 1; −1 0] with Q = 0: the oscillation is unobservable, so H has eigenvalues ±i on
  // the imaginary axis and no stabilising solution exists.
  Matrix2d A;
  A << 0.0, 1.0, -1.0, 0.0;
  const Matrix2x1d B(0.0, 1.0);
  const Matrix2d Q = Matrix2d::Zero();
  const Matrix1d R = Matrix1d::Identity();
  for (const Solver solver : {Solver::kSchur, Solver::kCare}) {
    SCOPED_TRACE(Name(solver));
    const CareResult<2> result = Solve<2, 1>(solver, A, B, Q, R);
    EXPECT_EQ(result.status, CareStatus::kNoStabilisingSolution)
        << ToString(result.status) << ": " << result.detail;
  }
  EXPECT_FALSE((SolveCareDoubling<2, 1>(A, B, Q, R).ok()));
}

TEST(CareBlockSplit, BlockDiagonalSdreProblemIsSplit) {
  for (int index = 0; index < 5; ++index) {
    const testing::CareInstance c = testing::MakeNearEquilibriumInstance(
        11, index, /*perturbation=*/1e-3, /*coupled=*/false, /*orbital_terms=*/true);
    const CareResult<12> split = SolveCare<12, 6>(c.A, c.B, c.Q, c.R);
    EXPECT_EQ(split.method, CareMethod::kBlockSplit);
    const CareResult<12> schur = SolveCareSchur<12, 6>(c.A, c.B, c.Q, c.R);
    // std::string + std::string: with the check no longer inlined, GCC 12 reports a false
    // -Warray-bounds for const char* + std::string&& here (the string's move, after inlining).
    ExpectStabilisingSolution<12, 6>(std::string("split vs Schur ") + std::to_string(index), c.A,
                                     c.B, c.Q, c.R, split, schur.P);
    EXPECT_TRUE((split.P.topRightCorner<6, 6>().array() == 0.0).all());
    EXPECT_GT(split.iterations, 0);
    // The reported residuals are combined from the halves' term norms (root sum of squares);
    // they must equal the whole problem's evaluated directly on the 12×12 data. The block
    // products are the same numbers (the off-diagonal terms are exact zeros), so only the
    // summation order of the norms differs: 1e-12 relative is ≈ 4500 ε.
    Eigen::Matrix<double, 12, 12> G;
    Eigen::Matrix<double, 12, 12> Q_sym;
    ASSERT_EQ((internal::PrepareCare<12, 6>(c.A, c.B, c.Q, c.R, G, Q_sym)), nullptr);
    Eigen::Matrix<double, 12, 12> A_closed;
    const internal::Residuals whole =
        internal::ComputeResiduals<12>(c.A, G, Q_sym, split.P, A_closed);
    EXPECT_NEAR(split.relative_residual, whole.relative, 1e-12 * whole.relative);
    EXPECT_NEAR(split.normalized_residual, whole.normalized, 1e-12 * whole.normalized);

    CareOptions no_split;
    no_split.allow_block_split = false;
    EXPECT_EQ((SolveCare<12, 6>(c.A, c.B, c.Q, c.R, no_split).method), CareMethod::kDoubling);
    CareOptions explicit_split;
    explicit_split.split_size = 6;
    EXPECT_EQ((SolveCare<12, 6>(c.A, c.B, c.Q, c.R, explicit_split).method),
              CareMethod::kBlockSplit);
    CareOptions unsupported_split;
    unsupported_split.split_size = 4;
    EXPECT_NE((SolveCare<12, 6>(c.A, c.B, c.Q, c.R, unsupported_split).method),
              CareMethod::kBlockSplit);
  }
}

TEST(CareBlockSplit, CoupledProblemIsNotSplit) {
  const testing::CareInstance c = testing::MakeSdreInstance(3, 0);
  EXPECT_NE((SolveCare<12, 6>(c.A, c.B, c.Q, c.R).method), CareMethod::kBlockSplit);
}

TEST(CareBlockSplit, RecursiveSplitOfDiagonalProblem) {
  // 2×2 diagonal problem → two scalar CAREs with closed forms.
  const Matrix2d A = Eigen::Vector2d(1.0, -2.0).asDiagonal();
  const Matrix2d B = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  const Matrix2d Q = Eigen::Vector2d(2.0, 1.0).asDiagonal();
  const Matrix2d R = Eigen::Vector2d(1.0, 4.0).asDiagonal();
  const CareResult<2> result = SolveCare<2, 2>(A, B, Q, R);
  EXPECT_EQ(result.method, CareMethod::kBlockSplit);
  Matrix2d P_exact = Matrix2d::Zero();
  P_exact(0, 0) = (1.0 + std::sqrt(1.0 + 2.0)) * 1.0;
  P_exact(1, 1) = (-2.0 + std::sqrt(4.0 + 0.25 * 1.0 / 4.0)) * 4.0 / 0.25;
  ExpectStabilisingSolution<2, 2>("diagonal split", A, B, Q, R, result, P_exact,
                                  kClosedFormTolerance);
}

TEST(CareFallback, FailedFastPathFallsBackToSchur) {
  const testing::CareInstance c = testing::MakeSdreInstance(5, 1);
  CareOptions options;
  options.max_doubling_iterations = 1;  // cannot converge in one doubling step
  const CareResult<12> doubling = SolveCareDoubling<12, 6>(c.A, c.B, c.Q, c.R, options);
  EXPECT_EQ(doubling.status, CareStatus::kNotConverged);
  const CareResult<12> result = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, options);
  EXPECT_TRUE(result.ok()) << ToString(result.status) << ": " << result.detail;
  EXPECT_TRUE(result.fell_back);
  EXPECT_EQ(result.method, CareMethod::kSchur);
  EXPECT_EQ(result.iterations, 1);

  CareOptions schur_only;
  schur_only.allow_fast_path = false;
  const CareResult<12> schur = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, schur_only);
  EXPECT_EQ(schur.method, CareMethod::kSchur);
  EXPECT_FALSE(schur.fell_back);
  EXPECT_EQ(schur.iterations, 0);
}

TEST(CareFallback, ResidualToleranceIsEnforced) {
  // An unreachable tolerance: every method reports kResidualTooLarge, never success.
  const testing::CareInstance c = testing::MakeSdreInstance(5, 2);
  CareOptions options;
  options.residual_tolerance = 1e-30;
  options.normalized_residual_tolerance = 0.0;
  EXPECT_EQ((SolveCareSchur<12, 6>(c.A, c.B, c.Q, c.R, options).status),
            CareStatus::kResidualTooLarge);
  const CareResult<12> result = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, options);
  EXPECT_EQ(result.status, CareStatus::kResidualTooLarge);
  EXPECT_TRUE(result.fell_back);
}

TEST(CareStrings, AllEnumeratorsHaveNames) {
  EXPECT_STREQ(ToString(CareStatus::kSuccess), "success");
  EXPECT_STREQ(ToString(CareStatus::kNoStabilisingSolution), "no stabilising solution");
  EXPECT_STREQ(ToString(CareStatus::kNotConverged), "not converged");
  EXPECT_STREQ(ToString(CareStatus::kResidualTooLarge), "residual too large");
  EXPECT_STREQ(ToString(CareStatus::kInvalidInput), "invalid input");
  EXPECT_STREQ(ToString(CareMethod::kSchur), "schur");
  EXPECT_STREQ(ToString(CareMethod::kDoubling), "doubling");
  EXPECT_STREQ(ToString(CareMethod::kBlockSplit), "block split");
}

}  // namespace
}  // namespace tumbledock::riccati
