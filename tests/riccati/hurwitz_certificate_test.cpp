// The Lyapunov certificate of Hurwitz-ness (riccati/hurwitz_certificate.h) against Eigen's
// general eigensolver: it must never certify a matrix with an eigenvalue in the closed right
// half-plane (whatever P is offered), must certify stable matrices with their own Lyapunov
// solution, and its bound must lie above the exact abscissa. In the CARE solvers it must change
// nothing but max_closed_loop_real_part (same P, same status) and fall back to the exact
// abscissa where it is inconclusive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <Eigen/Dense>

#include "riccati/care.h"
#include "riccati/hurwitz_certificate.h"
#include "sdre_instances.h"
#include "support/eigen_oracles.h"

namespace tumbledock::riccati {
namespace {

using testing::SplitMix64;

template <int N>
using Mat = Eigen::Matrix<double, N, N>;

template <int N>
Mat<N> RandomMatrix(SplitMix64& rng, double amplitude) {
  Mat<N> X;
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) X(i, j) = rng.Uniform(-amplitude, amplitude);
  }
  return X;
}

template <int N>
double ExactAbscissa(const Mat<N>& X) {
  return test_support::EigenSolverMaxRealPart<N>(X);
}

/// Symmetric positive definite, condition number up to ≈ 1e4.
template <int N>
Mat<N> RandomSpd(SplitMix64& rng) {
  const Mat<N> X = RandomMatrix<N>(rng, 1.0);
  return X * X.transpose() + 1e-4 * Mat<N>::Identity();
}

/// X with AᵀX + XA = −C by the n²×n² Kronecker system (dense LU; independent of the library's
/// symmetric Lyapunov operator), symmetrised.
template <int N>
Mat<N> LyapunovSolution(const Mat<N>& A, const Mat<N>& C) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(N * N, N * N);
  const Mat<N> I = Mat<N>::Identity();
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      for (int l = 0; l < N; ++l) {
        for (int k = 0; k < N; ++k) {
          // vec(AᵀX + XA) = (I ⊗ Aᵀ + Aᵀ ⊗ I)·vec(X), column-major vec.
          K(j * N + i, l * N + k) = I(j, l) * A(k, i) + A(l, j) * I(i, k);
        }
      }
    }
  }
  const Eigen::Map<const Eigen::VectorXd> c(C.data(), N * N);
  const Eigen::VectorXd x = K.fullPivLu().solve(-c);
  Mat<N> X = Eigen::Map<const Mat<N>>(x.data());
  return 0.5 * (X + X.transpose());
}

// A matrix with max Re λ ≥ 0 is never certified, whatever symmetric P it is offered: random
// positive definite P, the Lyapunov solution of the matrix mirrored into the left half-plane,
// and (for marginal shifts) P close to the Lyapunov solution of the stable neighbour, where an
// uncareful rounding argument would let it through.
template <int N>
void CheckNeverCertifiesUnstable(std::uint64_t seed) {
  SplitMix64 rng(seed);
  const double kShifts[] = {0.0, 1e-15, 1e-12, 1e-8, 1e-3, 0.3};
  int tried = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Mat<N> X = RandomMatrix<N>(rng, trial % 2 == 0 ? 1.0 : 100.0);
    const double shift = kShifts[trial % 6] * X.norm();
    // Max Re λ moved to +shift (to rounding: checked below with the exact abscissa).
    const Mat<N> A = X - (ExactAbscissa<N>(X) - shift) * Mat<N>::Identity();
    const double abscissa = ExactAbscissa<N>(A);
    if (abscissa < 0.0) continue;  // rounding made it stable: not a test of this property
    ++tried;
    const Mat<N> stable_neighbour = A - (abscissa + 1e-6 * X.norm()) * Mat<N>::Identity();
    const Mat<N> candidates[] = {RandomSpd<N>(rng), LyapunovSolution<N>(-A, Mat<N>::Identity()),
                                 LyapunovSolution<N>(stable_neighbour, Mat<N>::Identity()),
                                 LyapunovSolution<N>(stable_neighbour, RandomSpd<N>(rng))};
    for (const Mat<N>& P : candidates) {
      const internal::HurwitzCertificate c = internal::CertifyHurwitz<N>(A, P);
      EXPECT_FALSE(c.certified) << "n = " << N << ", trial " << trial << ", max Re λ = "
                                << abscissa << ", bound " << c.max_real_part_bound;
    }
  }
  EXPECT_GE(tried, 150) << "too few unstable cases";
}

TEST(HurwitzCertificate, NeverCertifiesAnUnstableMatrix) {
  CheckNeverCertifiesUnstable<2>(1);
  CheckNeverCertifiesUnstable<3>(2);
  CheckNeverCertifiesUnstable<6>(3);
  CheckNeverCertifiesUnstable<12>(4);
}

// Stable matrices with their Lyapunov solution for a positive definite right-hand side are
// certified (when their stability margin is well above rounding), with a bound ≥ the exact
// abscissa and < 0.
template <int N>
void CheckCertifiesStable(std::uint64_t seed) {
  SplitMix64 rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat<N> X = RandomMatrix<N>(rng, trial % 2 == 0 ? 1.0 : 100.0);
    const double margin = (trial % 3 == 0 ? 1e-4 : 0.1) * X.norm();
    const Mat<N> A = X - (ExactAbscissa<N>(X) + margin) * Mat<N>::Identity();
    const Mat<N> P = LyapunovSolution<N>(A, trial % 2 == 0 ? Mat<N>::Identity() : RandomSpd<N>(rng));
    const internal::HurwitzCertificate c = internal::CertifyHurwitz<N>(A, P);
    const double abscissa = ExactAbscissa<N>(A);
    ASSERT_TRUE(c.certified) << "n = " << N << ", trial " << trial << ", max Re λ = " << abscissa;
    EXPECT_LT(c.max_real_part_bound, 0.0);
    EXPECT_GE(c.max_real_part_bound, abscissa) << "n = " << N << ", trial " << trial;
  }
}

TEST(HurwitzCertificate, CertifiesStableMatricesWithTheirLyapunovFunction) {
  CheckCertifiesStable<2>(11);
  CheckCertifiesStable<3>(12);
  CheckCertifiesStable<6>(13);
  CheckCertifiesStable<12>(14);
}

// Scalar CARE 2aP − P²b²/r + q = 0 (a = b = q = r = 1): P = 1 ± √2. The stabilising root is
// certified with the exact bound −√2 (for n = 1 the bound is the eigenvalue); the anti-stabilising
// one (closed loop +√2, P < 0) is not.
TEST(HurwitzCertificate, ScalarRiccatiRoots) {
  const Mat<1> stabilising = Mat<1>::Constant(1.0 + std::sqrt(2.0));
  const Mat<1> anti = Mat<1>::Constant(1.0 - std::sqrt(2.0));
  const internal::HurwitzCertificate good =
      internal::CertifyHurwitz<1>(Mat<1>::Constant(1.0) - stabilising, stabilising);
  ASSERT_TRUE(good.certified);
  // The bound is the eigenvalue up to the rounding shift of the certificate (≈ 10 ε relative),
  // and never below it.
  constexpr double kShiftSlack = 1e-13;
  EXPECT_GE(good.max_real_part_bound, -std::sqrt(2.0));
  EXPECT_NEAR(good.max_real_part_bound, -std::sqrt(2.0), kShiftSlack);
  EXPECT_FALSE(internal::CertifyHurwitz<1>(Mat<1>::Constant(1.0) - anti, anti).certified);
  // A marginally stable (skew) matrix with P = I: M = 0, never certified.
  Mat<2> skew;
  skew << 0.0, 1.0, -1.0, 0.0;
  EXPECT_FALSE(internal::CertifyHurwitz<2>(skew, Mat<2>::Identity()).certified);
}

CareOptions CertificateOptions() {
  CareOptions options;
  options.closed_loop_check = ClosedLoopCheck::kLyapunovCertificate;
  return options;
}

// On SDRE-shaped instances (Q ≻ 0) every method gives bit-identical P and the same status with
// the certificate, which is conclusive there and bounds the exact abscissa from above.
TEST(HurwitzCertificate, SolversGiveTheSamePAndStatus) {
  const CareOptions exact_options;
  const CareOptions certificate_options = CertificateOptions();
  for (int i = 0; i < 40; ++i) {
    const testing::CareInstance c =
        i % 2 == 0 ? testing::MakeSdreInstance(77, i)
                   : testing::MakeNearEquilibriumInstance(77, i, 1e-3, /*coupled=*/false,
                                                          /*orbital_terms=*/true);
    const CareResult<12> exact = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, exact_options);
    const CareResult<12> certified = SolveCare<12, 6>(c.A, c.B, c.Q, c.R, certificate_options);
    ASSERT_EQ(exact.status, CareStatus::kSuccess) << i;
    EXPECT_EQ(certified.status, exact.status) << i;
    EXPECT_EQ(certified.method, exact.method) << i;
    EXPECT_TRUE(certified.P == exact.P) << i;
    EXPECT_FALSE(exact.max_closed_loop_real_part_is_bound);
    EXPECT_TRUE(certified.max_closed_loop_real_part_is_bound) << i;
    EXPECT_GE(certified.max_closed_loop_real_part, exact.max_closed_loop_real_part) << i;
    EXPECT_LT(certified.max_closed_loop_real_part, 0.0) << i;
    const CareResult<12> doubling =
        SolveCareDoubling<12, 6>(c.A, c.B, c.Q, c.R, certificate_options);
    const CareResult<12> doubling_exact = SolveCareDoubling<12, 6>(c.A, c.B, c.Q, c.R, exact_options);
    EXPECT_TRUE(doubling.P == doubling_exact.P) << i;
    EXPECT_EQ(doubling.status, CareStatus::kSuccess) << i;
  }
}

// Q = diag(1, 0) with an unweighted, open-loop stable second state: P = diag(1 + √2, 0) is
// singular (the certificate is inconclusive), so the exact abscissa is computed and reported.
TEST(HurwitzCertificate, InconclusiveFallsBackToTheExactAbscissa) {
  Mat<2> A;
  A << 1.0, 0.0, 0.0, -2.0;
  const Eigen::Matrix<double, 2, 1> B(1.0, 0.0);
  Mat<2> Q = Mat<2>::Zero();
  Q(0, 0) = 1.0;
  const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Identity();
  const CareResult<2> exact = SolveCare<2, 1>(A, B, Q, R);
  const CareResult<2> certified = SolveCare<2, 1>(A, B, Q, R, CertificateOptions());
  ASSERT_EQ(exact.status, CareStatus::kSuccess) << exact.detail;
  EXPECT_EQ(certified.status, CareStatus::kSuccess) << certified.detail;
  EXPECT_TRUE(certified.P == exact.P);
  EXPECT_FALSE(certified.max_closed_loop_real_part_is_bound);
  EXPECT_EQ(certified.max_closed_loop_real_part, exact.max_closed_loop_real_part);
}

}  // namespace
}  // namespace tumbledock::riccati
