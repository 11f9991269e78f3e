#pragma once
/// Shared assertions of the CARE tests: what defines a stabilising solution.
///
/// IndependentResidual and ExpectStabilisingSolution are instantiated once, in care_checks.cpp
/// (and care_checks_sdre.cpp), for the (N, M) of TUMBLEDOCK_RICCATI_TEST_FOR_EACH_SIZE below: each
/// brings Eigen's symmetric and general eigensolvers, ≈ 20 s of compile time per size that every
/// test file using it paid again (issue 13). Another size is instantiated where it is used.
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "riccati/care.h"
#include "support/eigen_oracles.h"

namespace tumbledock::riccati::testing {

/// Relative difference to an oracle: both are backward stable; the CAREs here have condition
/// numbers ≪ 1e7, so 1e-8 leaves margin (the requirement of the issue).
inline constexpr double kOracleRelativeDifference = 1e-8;
/// Relative residual ‖AᵀP+PA−PGP+Q‖_F/‖Q‖_F: the accuracy requirement.
inline constexpr double kMaxRelativeResidual = 1e-12;
/// Normalized residual ‖R(P)‖/(‖Q‖ + 2‖PA‖ + ‖PGP‖) at the rounding level (≈ 2000 ε: sums
/// of 12-term products of entries spanning 1e-6..1e5); checked where ‖R(P)‖/‖Q‖ ≤ 1e-12 is
/// out of reach of double precision (worst seen: 1.3e-13).
inline constexpr double kMaxNormalizedResidual = 5e-13;
/// P is symmetrised by every method, so it is symmetric to rounding of one addition.
inline constexpr double kSymmetryTolerance = 1e-14;
/// Smallest eigenvalue of P ≥ −this·‖P‖: rounding of a symmetric eigensolver (≈ n·ε).
inline constexpr double kPsdTolerance = 1e-12;
/// The reported max Re λ(A − GP) agrees with an independent EigenSolver to this·‖A − GP‖.
inline constexpr double kClosedLoopAgreement = 1e-9;

/// Independent G = B·R⁻¹·Bᵀ (plain inverse; fine in tests).
template <int N, int M>
Eigen::Matrix<double, N, N> InputWeight(const Eigen::Matrix<double, N, M>& B,
                                        const Eigen::Matrix<double, M, M>& R) {
  return B * R.inverse() * B.transpose();
}

/// ‖AᵀP+PA−PGP+Q‖_F / ‖Q‖_F, recomputed independently of the library.
template <int N, int M>
double IndependentResidual(const Eigen::Matrix<double, N, N>& A,
                           const Eigen::Matrix<double, N, M>& B,
                           const Eigen::Matrix<double, N, N>& Q,
                           const Eigen::Matrix<double, M, M>& R,
                           const Eigen::Matrix<double, N, N>& P) {
  const Eigen::Matrix<double, N, N> G = InputWeight<N, M>(B, R);
  const Eigen::Matrix<double, N, N> residual = A.transpose() * P + P * A - P * G * P + Q;
  return residual.norm() / Q.norm();
}

/// max Re λ(X) by Eigen's general eigensolver (independent of the library's spectral abscissa).
template <int N>
double MaxRealPart(const Eigen::Matrix<double, N, N>& X) {
  return test_support::EigenSolverMaxRealPart<N>(X);
}

/// Asserts that `result` is a stabilising solution of (A, B, Q, R), equal to `P_reference`
/// (relative Frobenius difference), with every diagnostic consistent.
template <int N, int M>
void ExpectStabilisingSolution(const std::string& what, const Eigen::Matrix<double, N, N>& A,
                               const Eigen::Matrix<double, N, M>& B,
                               const Eigen::Matrix<double, N, N>& Q,
                               const Eigen::Matrix<double, M, M>& R, const CareResult<N>& result,
                               const Eigen::Matrix<double, N, N>& P_reference,
                               double max_relative_difference = kOracleRelativeDifference,
                               double max_residual = kMaxRelativeResidual) {
  SCOPED_TRACE(what);
  ASSERT_EQ(result.status, CareStatus::kSuccess)
      << "status " << ToString(result.status) << " (" << result.detail << "), method "
      << ToString(result.method) << ", residual " << result.relative_residual;
  const Eigen::Matrix<double, N, N>& P = result.P;
  const double difference = (P - P_reference).norm() / P_reference.norm();
  EXPECT_LE(difference, max_relative_difference)
      << "P =\n" << P << "\nreference =\n" << P_reference << "\nmethod " << ToString(result.method)
      << ", fell back " << result.fell_back;
  const double residual = IndependentResidual<N, M>(A, B, Q, R, P);
  EXPECT_LE(residual, max_residual) << "P =\n" << P;
  EXPECT_LE(result.relative_residual, max_residual);
  EXPECT_LE(result.normalized_residual, kMaxNormalizedResidual);
  EXPECT_LE((P - P.transpose()).norm(), kSymmetryTolerance * P.norm()) << "P =\n" << P;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(P);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -kPsdTolerance * P.norm())
      << "eigenvalues of P: " << eig.eigenvalues().transpose();
  const Eigen::Matrix<double, N, N> A_closed = A - InputWeight<N, M>(B, R) * P;
  const double max_real = MaxRealPart<N>(A_closed);
  EXPECT_LT(max_real, 0.0) << "closed loop not Hurwitz";
  EXPECT_NEAR(result.max_closed_loop_real_part, max_real, kClosedLoopAgreement * A_closed.norm());
}

/// The (N, M) instantiated once (care_checks.cpp: the closed forms; care_checks_sdre.cpp: the
/// SDRE-shaped problem and its halves).
#define TUMBLEDOCK_RICCATI_TEST_FOR_EACH_SIZE(X) X(1, 1) X(2, 1) X(2, 2) X(6, 3) X(12, 6)
#define TUMBLEDOCK_RICCATI_TEST_CHECKS(EXTERN, N, M)                                            \
  EXTERN template double IndependentResidual<N, M>(                                           \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, N, M>&,                \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, M, M>&,                \
      const Eigen::Matrix<double, N, N>&);                                                    \
  EXTERN template void ExpectStabilisingSolution<N, M>(                                       \
      const std::string&, const Eigen::Matrix<double, N, N>&,                                 \
      const Eigen::Matrix<double, N, M>&, const Eigen::Matrix<double, N, N>&,                \
      const Eigen::Matrix<double, M, M>&, const CareResult<N>&,                               \
      const Eigen::Matrix<double, N, N>&, double, double);
#define TUMBLEDOCK_RICCATI_TEST_DECLARE_CHECKS(N, M) TUMBLEDOCK_RICCATI_TEST_CHECKS(extern, N, M)
TUMBLEDOCK_RICCATI_TEST_FOR_EACH_SIZE(TUMBLEDOCK_RICCATI_TEST_DECLARE_CHECKS)
#undef TUMBLEDOCK_RICCATI_TEST_DECLARE_CHECKS

}  // namespace tumbledock::riccati::testing
