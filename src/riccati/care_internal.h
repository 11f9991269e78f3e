#pragma once
/// Private helpers of the CARE solvers (not installed, not included by users).
///  * PrepareCare: input checks and G = B·R⁻¹·Bᵀ = Wᵀ·W, W = L⁻¹·Bᵀ, R = L·Lᵀ (Cholesky).
///  * FinishCare: relative residual ‖AᵀP + PA − PGP + Q‖_F / max(‖Q‖_F, floor) and
///    max Re λ(A − G·P), then the final status.
/// All fixed-size Eigen, no heap allocation.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "riccati/care.h"

namespace tumbledock::riccati::internal {

/// Sizes with explicit instantiations. The halves (N/2, M/2) of every even pair must be in
/// the list too (SolveCare splits recursively).
#define TUMBLEDOCK_RICCATI_FOR_EACH_SIZE(X) \
  X(1, 1) X(2, 1) X(2, 2) X(3, 3) X(6, 3) X(12, 6)

/// Q and R are built symmetric by callers; allow only rounding-level asymmetry.
inline constexpr double kSymmetryTolerance = 1e-12;
/// Floor of the residual denominator as a fraction of the equation's terms (Q = 0 case).
inline constexpr double kResidualFloorFraction = 1e-3;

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

/// max Re λ(X): Eigen's real Schur form without Schur vectors; a 2×2 diagonal block holds a
/// complex pair whose real part is half its trace.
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

/// Relative residual of P as defined in CareOptions; also returns A − G·P.
template <int N>
double RelativeResidual(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q, const MatN<N>& P,
                        MatN<N>& A_closed) {
  MatN<N> PA;
  PA.noalias() = P * A;
  MatN<N> GP;
  GP.noalias() = G * P;
  MatN<N> PGP;
  PGP.noalias() = P * GP;
  A_closed = A - GP;
  const MatN<N> residual = PA.transpose() + PA - PGP + Q;
  const double denominator =
      std::max({Q.norm(), kResidualFloorFraction * (2.0 * PA.norm() + PGP.norm()),
                std::numeric_limits<double>::min()});
  return residual.norm() / denominator;
}

/// Fills residual and closed-loop diagnostics and decides the final status of a P that a
/// method produced.
template <int N>
void FinishCare(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q, const CareOptions& options,
                CareResult<N>& result) {
  MatN<N> A_closed;
  result.relative_residual = RelativeResidual<N>(A, G, Q, result.P, A_closed);
  result.max_closed_loop_real_part = MaxRealEigenvalue<N>(A_closed);
  if (!result.P.allFinite() || !std::isfinite(result.relative_residual)) {
    result.status = CareStatus::kNotConverged;
    result.detail = "non-finite solution";
  } else if (!(result.max_closed_loop_real_part < 0.0)) {
    result.status = CareStatus::kNoStabilisingSolution;
    result.detail = "closed loop A - G*P is not Hurwitz";
  } else if (!(result.relative_residual <= options.residual_tolerance)) {
    result.status = CareStatus::kResidualTooLarge;
    result.detail = "relative residual above tolerance";
  } else {
    result.status = CareStatus::kSuccess;
  }
}

}  // namespace tumbledock::riccati::internal
