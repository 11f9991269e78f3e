#pragma once
/// Private helpers of the CARE solvers (not installed, not included by users).
///  * PrepareCare: input checks and G = B·R⁻¹·Bᵀ = Wᵀ·W, W = L⁻¹·Bᵀ, R = L·Lᵀ (Cholesky).
///  * FinishCare: relative residual ‖AᵀP + PA − PGP + Q‖_F / max(‖Q‖_F, floor) and
///    max Re λ(A − G·P), then the final status.
/// All fixed-size Eigen, no heap allocation.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Dense>
#include <lapacke.h>

#include "riccati/care.h"

namespace tumbledock::riccati::internal {

/// Sizes with explicit instantiations. The halves (N/2, M/2) of every even pair must be in
/// the list too (SolveCare splits recursively).
#define TUMBLEDOCK_RICCATI_FOR_EACH_SIZE(X) \
  X(1, 1) X(2, 1) X(2, 2) X(3, 3) X(6, 3) X(12, 6)

/// Q and R are built symmetric by callers; allow only rounding-level asymmetry.
inline constexpr double kSymmetryTolerance = 1e-12;
/// Floor of the relative-residual denominator as a fraction of the equation's terms: only
/// matters when ‖Q‖ is negligible (Q = 0), never for ‖Q‖ within 1e8 of the terms.
inline constexpr double kResidualFloorFraction = 1e-8;

template <int N>
using MatN = Eigen::Matrix<double, N, N>;

template <int N>
bool IsSymmetric(const MatN<N>& X) {
  const double scale = std::max(X.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  return (X - X.transpose()).cwiseAbs().maxCoeff() <= kSymmetryTolerance * scale;
}

/// Checks the input and forms G and the symmetric part of Q. Returns a reason string
/// (static) when the input is invalid, nullptr when it is fine.
template <int N, int M>
const char* PrepareCare(const MatN<N>& A, const Eigen::Matrix<double, N, M>& B, const MatN<N>& Q,
                        const Eigen::Matrix<double, M, M>& R, MatN<N>& G, MatN<N>& Q_sym) {
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    return "non-finite entry in A, B, Q or R";
  }
  if (!IsSymmetric<N>(Q)) return "Q is not symmetric";
  if (!IsSymmetric<M>(R)) return "R is not symmetric";
  const Eigen::Matrix<double, M, M> R_sym = 0.5 * (R + R.transpose());
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(R_sym);
  if (llt.info() != Eigen::Success) return "R is not positive definite (Cholesky failed)";
  Eigen::Matrix<double, M, N> W = B.transpose();
  llt.matrixL().solveInPlace(W);
  G.noalias() = W.transpose() * W;
  if (!G.allFinite()) return "B·R⁻¹·Bᵀ is not finite (R nearly singular)";
  Q_sym = 0.5 * (Q + Q.transpose());
  return nullptr;
}

/// max Re λ(X) by Eigen's real Schur form without Schur vectors; a 2×2 diagonal block holds
/// a complex pair whose real part is half its trace. For n = 12 ≈ 13 µs here, faster than
/// LAPACK dgehrd + dhseqr (≈ 20 µs, MaxRealEigenvalueLapack, kept for comparison).
template <int N>
double MaxRealEigenvalue(const MatN<N>& X) {
  if constexpr (N == 1) {
    return X(0, 0);
  } else {
    const Eigen::RealSchur<MatN<N>> schur(X, /*computeU=*/false);
    if (schur.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
    const MatN<N>& T = schur.matrixT();
    double max_real = -std::numeric_limits<double>::infinity();
    int i = 0;
    while (i < N) {
      if (i + 1 < N && T(i + 1, i) != 0.0) {
        max_real = std::max(max_real, 0.5 * (T(i, i) + T(i + 1, i + 1)));
        i += 2;
      } else {
        max_real = std::max(max_real, T(i, i));
        i += 1;
      }
    }
    return max_real;
  }
}

/// max Re λ(X): LAPACK dgehrd (Hessenberg form) + dhseqr (JOB='E', COMPZ='N': eigenvalues
/// only, small-matrix double-shift QR dlahqr), workspaces on the stack. Slower than Eigen's
/// for n = 12 here (bench/riccati_bench.cpp); not used by the solvers.
template <int N>
double MaxRealEigenvalueLapack(const MatN<N>& X) {
  if constexpr (N == 1) {
    return X(0, 0);
  } else {
    constexpr int kLwork = 32 * N;
    MatN<N> h = X;
    std::array<double, N> tau{};
    std::array<double, N> wr{};
    std::array<double, N> wi{};
    std::array<double, kLwork> work{};
    double z_unused = 0.0;
    lapack_int info = LAPACKE_dgehrd_work(LAPACK_COL_MAJOR, N, 1, N, h.data(), N, tau.data(),
                                          work.data(), kLwork);
    if (info == 0) {
      info = LAPACKE_dhseqr_work(LAPACK_COL_MAJOR, 'E', 'N', N, 1, N, h.data(), N, wr.data(),
                                 wi.data(), &z_unused, 1, work.data(), kLwork);
    }
    if (info != 0) return MaxRealEigenvalue<N>(X);
    double max_real = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < N; ++i) max_real = std::max(max_real, wr[static_cast<std::size_t>(i)]);
    return max_real;
  }
}

/// Both residual measures of P (see CareOptions); also returns A − G·P.
struct Residuals {
  double relative = 0.0;    ///< ‖R(P)‖_F / max(‖Q‖_F, floor)
  double normalized = 0.0;  ///< ‖R(P)‖_F / (‖Q‖_F + 2‖PA‖_F + ‖PGP‖_F)
};

template <int N>
Residuals ComputeResiduals(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q,
                           const MatN<N>& P, MatN<N>& A_closed) {
  MatN<N> PA;
  PA.noalias() = P * A;
  MatN<N> GP;
  GP.noalias() = G * P;
  MatN<N> PGP;
  PGP.noalias() = P * GP;
  A_closed = A - GP;
  const MatN<N> residual = PA.transpose() + PA - PGP + Q;
  const double residual_norm = residual.norm();
  const double q_norm = Q.norm();
  const double terms = 2.0 * PA.norm() + PGP.norm();
  Residuals r;
  r.relative = residual_norm / std::max({q_norm, kResidualFloorFraction * terms,
                                         std::numeric_limits<double>::min()});
  r.normalized =
      residual_norm / std::max(q_norm + terms, std::numeric_limits<double>::min());
  return r;
}

/// Relative residual of P as defined in CareOptions; also returns A − G·P.
template <int N>
double RelativeResidual(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q, const MatN<N>& P,
                        MatN<N>& A_closed) {
  return ComputeResiduals<N>(A, G, Q, P, A_closed).relative;
}

/// True if the residuals pass either tolerance of the options.
inline bool ResidualAccepted(double relative, double normalized, const CareOptions& options) {
  return relative <= options.residual_tolerance ||
         normalized <= options.normalized_residual_tolerance;
}

/// Fills residual and closed-loop diagnostics and decides the final status of a P that a
/// method produced.
template <int N>
void FinishCare(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q, const CareOptions& options,
                CareResult<N>& result) {
  MatN<N> A_closed;
  const Residuals r = ComputeResiduals<N>(A, G, Q, result.P, A_closed);
  result.relative_residual = r.relative;
  result.normalized_residual = r.normalized;
  result.max_closed_loop_real_part = MaxRealEigenvalue<N>(A_closed);
  if (!result.P.allFinite() || !std::isfinite(result.relative_residual)) {
    result.status = CareStatus::kNotConverged;
    result.detail = "non-finite solution";
  } else if (!(result.max_closed_loop_real_part < 0.0)) {
    result.status = CareStatus::kNoStabilisingSolution;
    result.detail = "closed loop A - G*P is not Hurwitz";
  } else if (!ResidualAccepted(r.relative, r.normalized, options)) {
    result.status = CareStatus::kResidualTooLarge;
    result.detail = "residual above tolerance";
  } else {
    result.status = CareStatus::kSuccess;
  }
}

}  // namespace tumbledock::riccati::internal
