#pragma once
/// Eigen's general eigensolver as an oracle for tests, compiled once (issue 13).
///
/// Eigen::EigenSolver is the heaviest template the tests use: each fixed size costs ≈ 10 s of
/// compile time (front-end template instantiation, the same for 2×2 as for 12×12), and the CARE
/// and controller tests instantiated it again in every translation unit that used it. The sizes
/// below are instantiated once, in eigen_oracles.cpp (the same code with the same flags; only
/// called instead of inlined); any other size is instantiated where it is used.
#include <complex>

#include <Eigen/Dense>

namespace tumbledock::test_support {

/// The eigenvalues of X by Eigen::EigenSolver<Matrix<double, N, N>>(X, compute_eigenvectors)
/// (real Schur form of the Hessenberg reduction; the eigenvalues do not depend on the flag, which
/// is passed so that a caller reproduces its own call exactly).
template <int N>
Eigen::Matrix<std::complex<double>, N, 1> GeneralEigenvalues(const Eigen::Matrix<double, N, N>& X,
                                                            bool compute_eigenvectors) {
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> solver(X, compute_eigenvectors);
  return solver.eigenvalues();
}

/// max Re λ(X) by Eigen's general eigensolver (eigenvalues only, no Schur shortcut of ours).
template <int N>
double EigenSolverMaxRealPart(const Eigen::Matrix<double, N, N>& X) {
  return GeneralEigenvalues<N>(X, /*compute_eigenvectors=*/false).real().maxCoeff();
}

/// The sizes instantiated once in eigen_oracles.cpp.
#define TUMBLEDOCK_TEST_EIGEN_ORACLE_FOR_EACH_N(X) X(1) X(2) X(3) X(6) X(12)
#define TUMBLEDOCK_TEST_DECLARE_EIGEN_ORACLE(N)                                         \
  extern template Eigen::Matrix<std::complex<double>, N, 1> GeneralEigenvalues<N>(      \
      const Eigen::Matrix<double, N, N>&, bool);
TUMBLEDOCK_TEST_EIGEN_ORACLE_FOR_EACH_N(TUMBLEDOCK_TEST_DECLARE_EIGEN_ORACLE)
#undef TUMBLEDOCK_TEST_DECLARE_EIGEN_ORACLE

}  // namespace tumbledock::test_support
