/// The warm start (simplified Newton–Kleinman from a guess) and its Lyapunov operator:
///  * SymmetricLyapunovOperator against an independent dense Kronecker solve (Eigen FullPivLU
///    of I⊗Aᵀ + Aᵀ⊗I on all n² entries), and its singularity flag;
///  * SolveCareWarmStart against SLICOT SB02OD from perturbed guesses on the attitude and
///    translation halves of SDRE-shaped instances (the blocks the controller solves);
///  * guesses that are not stabilising, not finite or far away never yield a wrong P: the
///    warm start reports failure and SolveCare's doubling/Schur chain solves the problem;
///  * a slowly varying family solved in sequence, as the SDRE loop does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "care_checks.h"
#include "riccati/care.h"
#include "riccati/symmetric_lyapunov.h"
#include "sdre_instances.h"
#include "slicot_oracle.h"

namespace tumbledock::riccati {
namespace {

using testing::CareInstance;
using testing::ExpectStabilisingSolution;
using testing::SplitMix64;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat6x3 = Eigen::Matrix<double, 6, 3>;
using Mat3 = Eigen::Matrix3d;

constexpr std::uint64_t kSeed = 20261213;
/// Random SDRE-shaped instances (each gives an attitude and a translation half).
constexpr int kInstances = 120;
/// Relative error of the perturbed guesses: larger than one SDRE step's change of P
/// (≈ 2e-3 nominal without extrapolation), so the test is harder than the use.
constexpr double kGuessError = 1e-2;
/// Steps from a 1e-2 guess: the chord rate is ∝ the guess error (≈ 2e-2 here), so after the
/// second step the operator is re-formed and Newton converges in 2–4 more (≤ 6 seen); 8 is the
/// solver's default limit, so this bounds "converged" rather than a count.
constexpr int kMaxStepsFromPerturbedGuess = 8;
/// Lyapunov solves: the operator's condition number is ≤ ≈ 1e2 for the shifted random
/// matrices below, so two backward-stable solutions agree to ≈ 1e2·n²·ε; 1e-12 leaves margin.
constexpr double kLyapunovAgreement = 1e-12;

/// A CARE of n states, m inputs.
template <int N, int M>
struct Problem {
  Eigen::Matrix<double, N, N> A, Q;
  Eigen::Matrix<double, N, M> B;
  Eigen::Matrix<double, M, M> R;
};

/// The attitude (half 0) or translation (half 1) block of an SDRE-shaped instance: each is a
/// stabilisable CARE on its own (B reaches ω, resp. v, and the kinematics couple the rest).
Problem<6, 3> Half(const CareInstance& c, int half) {
  Problem<6, 3> p;
  p.A = c.A.block<6, 6>(6 * half, 6 * half);
  p.B = c.B.block<6, 3>(6 * half, 3 * half);
  p.Q = c.Q.block<6, 6>(6 * half, 6 * half);
  p.R = c.R.block<3, 3>(3 * half, 3 * half);
  return p;
}

Mat6 Oracle(testing::SlicotCare& slicot, const Problem<6, 3>& p) {
  const testing::SlicotResult& oracle = slicot.SolveSb02od(p.A, p.B, p.Q, p.R);
  EXPECT_EQ(oracle.info, 0) << "SB02OD failed";
  return oracle.X;
}

/// Symmetric with entries uniform in [−1, 1).
template <int N>
Eigen::Matrix<double, N, N> RandomSymmetric(SplitMix64& rng) {
  Eigen::Matrix<double, N, N> S;
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i <= j; ++i) S(i, j) = S(j, i) = rng.Uniform(-1.0, 1.0);
  }
  return S;
}

/// X + relative·‖X‖·S/‖S‖ with S random symmetric.
template <int N>
Eigen::Matrix<double, N, N> Perturbed(const Eigen::Matrix<double, N, N>& X, double relative,
                                      SplitMix64& rng) {
  const Eigen::Matrix<double, N, N> S = RandomSymmetric<N>(rng);
  return X + relative * X.norm() / S.norm() * S;
}

template <int N>
void ExpectLyapunovSolvesLikeKronecker(int trials) {
  SplitMix64 rng(kSeed + N);
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::Matrix<double, N, N> A;
    for (int j = 0; j < N; ++j) {
      for (int i = 0; i < N; ++i) A(i, j) = rng.Uniform(-1.0, 1.0);
    }
    A.diagonal().array() -= N + 1.0;  // Gershgorin: Re λ ≤ −1, so |λ_i + λ_j| ≥ 2
    const Eigen::Matrix<double, N, N> C = RandomSymmetric<N>(rng);
    const internal::SymmetricLyapunovOperator<N> lyapunov(A);
    ASSERT_GT(lyapunov.pivot_ratio(), 1e-6);
    const Eigen::Matrix<double, N, N> X = lyapunov.Solve(C);

    // Independent: vec(AᵀX + XA) = (I⊗Aᵀ + Aᵀ⊗I)·vec(X) over all n² entries.
    constexpr int kN2 = N * N;
    const Eigen::Matrix<double, N, N> I = Eigen::Matrix<double, N, N>::Identity();
    Eigen::Matrix<double, kN2, kN2> K;
    for (int a = 0; a < N; ++a) {
      for (int b = 0; b < N; ++b) {
        K.template block<N, N>(a * N, b * N) = I(a, b) * A.transpose() + A(b, a) * I;
      }
    }
    const Eigen::Matrix<double, kN2, 1> c_vec =
        Eigen::Map<const Eigen::Matrix<double, kN2, 1>>(C.data());
    const Eigen::Matrix<double, kN2, 1> x_vec = K.fullPivLu().solve(c_vec);
    const Eigen::Matrix<double, N, N> X_reference =
        Eigen::Map<const Eigen::Matrix<double, N, N>>(x_vec.data());
    EXPECT_LE((X - X_reference).norm(), kLyapunovAgreement * X_reference.norm())
        << "n = " << N << ", trial " << trial;
    EXPECT_EQ((X - X.transpose()).norm(), 0.0);
    EXPECT_LE((A.transpose() * X + X * A - C).norm(), kLyapunovAgreement * C.norm());
  }
}

TEST(SymmetricLyapunovOperator, SolvesLikeADenseKroneckerSolve) {
  ExpectLyapunovSolvesLikeKronecker<1>(20);
  ExpectLyapunovSolvesLikeKronecker<2>(50);
  ExpectLyapunovSolvesLikeKronecker<3>(50);
  ExpectLyapunovSolvesLikeKronecker<6>(100);
}

TEST(SymmetricLyapunovOperator, FlagsEigenvaluesSummingToZero) {
  // λ = 1 and −1: AᵀX + XA = 0 has the solution X = e₁e₂ᵀ + e₂e₁ᵀ, so L is singular.
  Mat6 A = Mat6::Zero();
  A.diagonal() << 1.0, -1.0, -2.0, -3.0, -4.0, -5.0;
  A(0, 3) = 0.7;  // not diagonal, same spectrum
  const internal::SymmetricLyapunovOperator<6> lyapunov(A);
  EXPECT_LT(lyapunov.pivot_ratio(), 1e-12);
}

TEST(CareWarmStart, MatchesSlicotFromPerturbedGuesses) {
  testing::SlicotCare slicot(6, 3);
  SplitMix64 rng(kSeed);
  double worst_difference = 0.0;
  int worst_steps = 0;
  for (int i = 0; i < kInstances; ++i) {
    const CareInstance c = testing::MakeSdreInstance(kSeed, i);
    for (int half = 0; half < 2; ++half) {
      const Problem<6, 3> p = Half(c, half);
      const Mat6 X = Oracle(slicot, p);
      const Mat6 guess = Perturbed<6>(X, kGuessError, rng);
      const CareResult<6> r = SolveCareWarmStart<6, 3>(p.A, p.B, p.Q, p.R, guess);
      ExpectStabilisingSolution<6, 3>("instance " + std::to_string(i) + " half " +
                                          std::to_string(half),
                                      p.A, p.B, p.Q, p.R, r, X);
      EXPECT_EQ(r.method, CareMethod::kWarmStart);
      EXPECT_LE(r.iterations, kMaxStepsFromPerturbedGuess);
      worst_difference = std::max(worst_difference, (r.P - X).norm() / X.norm());
      worst_steps = std::max(worst_steps, r.iterations);
    }
  }
  std::printf("warm start from 1e-2 guesses, %d halves: max |P-P_sb02od|/|P_sb02od| = %.2e, "
              "max steps = %d\n",
              2 * kInstances, worst_difference, worst_steps);
}

TEST(CareWarmStart, ExactGuessNeedsAtMostTwoSteps) {
  // The first correction is rounding noise (≤ tolerance), or the second confirms it stalled.
  testing::SlicotCare slicot(6, 3);
  for (int i = 0; i < 20; ++i) {
    const Problem<6, 3> p = Half(testing::MakeSdreInstance(kSeed, i), i % 2);
    const Mat6 X = Oracle(slicot, p);
    const CareResult<6> r = SolveCareWarmStart<6, 3>(p.A, p.B, p.Q, p.R, X);
    ExpectStabilisingSolution<6, 3>("instance " + std::to_string(i), p.A, p.B, p.Q, p.R, r, X);
    EXPECT_LE(r.iterations, 2);
  }
}

TEST(CareWarmStart, NonStabilisingSolutionIsRejectedNeverReturned) {
  // Scalar a = b = q = r = 1: 2p − p² + 1 = 0 has p = 1 ± √2; only 1 + √2 gives a − p < 0.
  // From the guess 0 (A₀ = a unstable) the chord steps p ← (p² − 1)/2 contract (rate ≈ 0.4,
  // so the operator is re-formed: Newton) to 1 − √2.
  const Eigen::Matrix<double, 1, 1> one = Eigen::Matrix<double, 1, 1>::Ones();
  const Eigen::Matrix<double, 1, 1> zero = Eigen::Matrix<double, 1, 1>::Zero();
  const CareResult<1> warm = SolveCareWarmStart<1, 1>(one, one, one, one, zero);
  EXPECT_EQ(warm.status, CareStatus::kNotConverged);
  EXPECT_EQ(std::string(warm.detail), "warm start converged to a non-stabilising solution");

  const CareResult<1> solved = SolveCare<1, 1>(one, one, one, one, {}, &zero);
  ASSERT_TRUE(solved.ok()) << solved.detail;
  EXPECT_TRUE(solved.warm_start_rejected);
  EXPECT_EQ(solved.method, CareMethod::kDoubling);
  EXPECT_NEAR(solved.P(0, 0), 1.0 + std::sqrt(2.0), 1e-14);

  // The anti-stabilising solution itself as the guess: zero residual, still rejected.
  const Eigen::Matrix<double, 1, 1> anti =
      Eigen::Matrix<double, 1, 1>::Constant(1.0 - std::sqrt(2.0));
  EXPECT_FALSE((SolveCareWarmStart<1, 1>(one, one, one, one, anti).ok()));
}

TEST(CareWarmStart, UnusableGuessesFallBackToTheRightSolution) {
  testing::SlicotCare slicot(6, 3);
  for (int i = 0; i < 20; ++i) {
    const Problem<6, 3> p = Half(testing::MakeSdreInstance(kSeed, i), i % 2);
    const Mat6 X = Oracle(slicot, p);
    const Mat6 nan_guess = Mat6::Constant(std::nan(""));
    const CareResult<6> from_nan = SolveCareWarmStart<6, 3>(p.A, p.B, p.Q, p.R, nan_guess);
    EXPECT_EQ(from_nan.status, CareStatus::kNotConverged);
    const Mat6 guesses[] = {nan_guess, -X, 100.0 * X, Mat6::Zero()};
    for (const Mat6& guess : guesses) {
      const CareResult<6> r = SolveCare<6, 3>(p.A, p.B, p.Q, p.R, {}, &guess);
      ExpectStabilisingSolution<6, 3>("instance " + std::to_string(i), p.A, p.B, p.Q, p.R, r, X);
      // Either the warm start converged (to the stabilising P: checked above) or it was
      // rejected and doubling solved the problem.
      EXPECT_TRUE(r.method == CareMethod::kWarmStart || r.warm_start_rejected);
    }
  }
}

TEST(CareWarmStart, BlockSplitWarmStartsBothHalves) {
  testing::SlicotCare slicot(12, 6);
  SplitMix64 rng(kSeed + 99);
  for (int i = 0; i < 20; ++i) {
    CareInstance c = testing::MakeSdreInstance(kSeed, i);
    c.A.block<6, 6>(0, 6).setZero();
    c.A.block<6, 6>(6, 0).setZero();
    c.B.block<6, 3>(0, 3).setZero();
    c.B.block<6, 3>(6, 0).setZero();
    const testing::SlicotResult& oracle = slicot.SolveSb02od(c.A, c.B, c.Q, c.R);
    ASSERT_EQ(oracle.info, 0);
    const Eigen::Matrix<double, 12, 12> X = oracle.X;
    Eigen::Matrix<double, 12, 12> guess = Perturbed<12>(X, 1e-3, rng);  // off-diagonal junk too
    const CareResult<12> r = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, {}, &guess);
    ExpectStabilisingSolution<12, 6>("instance " + std::to_string(i), c.A, c.B, c.Q, c.R, r, X);
    EXPECT_EQ(r.method, CareMethod::kBlockSplit);
    EXPECT_FALSE(r.warm_start_rejected);
    EXPECT_LE(r.iterations, 2 * kMaxStepsFromPerturbedGuess);
  }
}

TEST(CareWarmStart, LargerThanTheLimitTheGuessIsIgnored) {
  // A coupled 12×6 problem does not split; n = 12 > kMaxWarmStartStates, so doubling solves it.
  const CareInstance c = testing::MakeSdreInstance(kSeed, 0);
  const CareResult<12> cold = SolveCare<12, 6>(c.A, c.B, c.Q, c.R);
  ASSERT_TRUE(cold.ok());
  const CareResult<12> r = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, {}, &cold.P);
  EXPECT_EQ(r.method, CareMethod::kDoubling);
  EXPECT_FALSE(r.warm_start_rejected);
  EXPECT_EQ(r.P, cold.P);
}

TEST(CareWarmStart, FollowsASlowlyVaryingFamilyInFewSteps) {
  // A(s) = A₀ + s·ΔA in 200 steps, each solved from the previous solution: the SDRE loop's use.
  // With |ΔA_ij| ≤ 5e-3 P changes by ≈ 3e-4 of ‖P‖ per step and the chord rate is ≈ 1e-3, so
  // ≈ ln(3e-4/1e-14)/ln(1e3) ≈ 3.5, i.e. 4 whole steps reach the tolerance (doubling: ≈ 12).
  const Problem<6, 3> base = Half(testing::MakeSdreInstance(kSeed, 7), 0);
  SplitMix64 rng(kSeed + 5);
  Mat6 dA;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) dA(i, j) = rng.Uniform(-5e-3, 5e-3);
  }
  constexpr int kSteps = 200;
  Problem<6, 3> p = base;
  CareResult<6> previous = SolveCare<6, 3>(p.A, p.B, p.Q, p.R);
  ASSERT_TRUE(previous.ok());
  int total_steps = 0;
  for (int k = 1; k <= kSteps; ++k) {
    p.A = base.A + (static_cast<double>(k) / kSteps) * dA;
    const CareResult<6> cold = SolveCareDoubling<6, 3>(p.A, p.B, p.Q, p.R);
    ASSERT_TRUE(cold.ok());
    const CareResult<6> warm = SolveCare<6, 3>(p.A, p.B, p.Q, p.R, {}, &previous.P);
    ExpectStabilisingSolution<6, 3>("step " + std::to_string(k), p.A, p.B, p.Q, p.R, warm,
                                    cold.P, 1e-12);
    EXPECT_EQ(warm.method, CareMethod::kWarmStart);
    total_steps += warm.iterations;
    previous = warm;
  }
  const double mean_steps = static_cast<double>(total_steps) / kSteps;
  std::printf("slowly varying family: %.2f warm-start steps per solve\n", mean_steps);
  EXPECT_LE(mean_steps, 4.0);
}

}  // namespace
}  // namespace tumbledock::riccati
