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
#include <cstring>
#include <limits>

#include <Eigen/Dense>
#include <lapacke.h>

#include "riccati/care.h"
#include "riccati/hurwitz_certificate.h"
#include "riccati/spectral_abscissa.h"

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

/// The checks of Q and R and G = B·R⁻¹·Bᵀ, Q_sym from scratch (PrepareCare's B, Q, R part).
template <int N, int M>
const char* PrepareConstantTerms(const Eigen::Matrix<double, N, M>& B, const MatN<N>& Q,
                                 const Eigen::Matrix<double, M, M>& R, MatN<N>& G, MatN<N>& Q_sym) {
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

/// Bitwise equality (a cache key: −0.0 and 0.0 differ, as they may in what is computed from them).
template <typename Matrix>
bool SameBits(const Matrix& a, const Matrix& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

/// Checks the input and forms G and the symmetric part of Q. Returns a reason string
/// (static) when the input is invalid, nullptr when it is fine.
/// An SDRE run asks at every control step with the same B, Q and R and a new A, so the part that
/// depends on B, Q and R only (the checks of Q and R, R's Cholesky, G) is remembered for the
/// calling thread's last kRemembered (B, Q, R), keyed by their bits: what it returns is what a
/// fresh computation returns, bit for bit (a split problem's two halves are two entries).
template <int N, int M>
const char* PrepareCare(const MatN<N>& A, const Eigen::Matrix<double, N, M>& B, const MatN<N>& Q,
                        const Eigen::Matrix<double, M, M>& R, MatN<N>& G, MatN<N>& Q_sym) {
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    return "non-finite entry in A, B, Q or R";
  }
  struct Remembered {
    Eigen::Matrix<double, N, M> B;
    MatN<N> Q, G, Q_sym;
    Eigen::Matrix<double, M, M> R;
    const char* why = nullptr;
    bool used = false;
  };
  constexpr std::size_t kRemembered = 4;
  thread_local std::array<Remembered, kRemembered> memo;
  thread_local std::size_t next = 0;
  for (const Remembered& m : memo) {
    if (m.used && SameBits(m.B, B) && SameBits(m.Q, Q) && SameBits(m.R, R)) {
      if (m.why == nullptr) {
        G = m.G;
        Q_sym = m.Q_sym;
      }
      return m.why;
    }
  }
  const char* why = PrepareConstantTerms<N, M>(B, Q, R, G, Q_sym);
  Remembered& m = memo[next];
  next = (next + 1) % kRemembered;
  m.B = B;
  m.Q = Q;
  m.R = R;
  if (why == nullptr) {  // G and Q_sym are not formed for an invalid input
    m.G = G;
    m.Q_sym = Q_sym;
  }
  m.why = why;
  m.used = true;
  return why;
}

/// The common start of every method: sets result.method, checks the input and forms G and
/// Q_sym (PrepareCare). Returns false, with result = kInvalidInput and the reason, when the
/// input is invalid.
template <int N, int M>
bool StartCare(const MatN<N>& A, const Eigen::Matrix<double, N, M>& B, const MatN<N>& Q,
               const Eigen::Matrix<double, M, M>& R, CareMethod method, CareResult<N>& result,
               MatN<N>& G, MatN<N>& Q_sym) {
  result.method = method;
  if (const char* why = PrepareCare<N, M>(A, B, Q, R, G, Q_sym)) {
    result.status = CareStatus::kInvalidInput;
    result.detail = why;
    return false;
  }
  return true;
}

/// X ← T⁻¹·X by Gauss–Jordan elimination with partial pivoting on the augmented row-major
/// [T | X] (fixed size, full-row updates so every row operation is one vectorised loop).
/// Why not Eigen's PartialPivLU::solve: for matrix right-hand sides it goes through the
/// blocked dynamic-size triangular solver, ≈ 2× slower for n = 6 and 12 (measured; see
/// docs/riccati.md). The pivots are those of LU with partial pivoting. Returns the pivot ratio
/// min|u_kk| / max|u_kk|, a cheap conditioning indicator (0 when T is singular or a pivot
/// is not finite; X is then unspecified).
template <int N, int K>
double GaussJordanSolveInPlace(const MatN<N>& T, Eigen::Matrix<double, N, K>& X) {
  Eigen::Matrix<double, N, N + K, Eigen::RowMajor> g;
  g.template leftCols<N>() = T;
  g.template rightCols<K>() = X;
  double min_pivot = std::numeric_limits<double>::infinity();
  double max_pivot = 0.0;
  for (int k = 0; k < N; ++k) {
    int p = k;
    double best = std::abs(g(k, k));
    for (int i = k + 1; i < N; ++i) {
      const double v = std::abs(g(i, k));
      if (v > best) {
        best = v;
        p = i;
      }
    }
    if (!(best > 0.0) || !std::isfinite(best)) return 0.0;
    min_pivot = std::min(min_pivot, best);
    max_pivot = std::max(max_pivot, best);
    if (p != k) g.row(k).swap(g.row(p));
    g.row(k) *= 1.0 / g(k, k);
    for (int i = 0; i < N; ++i) {
      if (i == k) continue;
      const double l = g(i, k);
      if (l != 0.0) g.row(i) -= l * g.row(k);
    }
  }
  X = g.template rightCols<K>();
  return min_pivot / max_pivot;
}

/// max Re λ(X) by Eigen's real Schur form without Schur vectors; a 2×2 diagonal block holds
/// a complex pair whose real part is half its trace. The reference for SpectralAbscissa and
/// its fallback (≈ 12 µs for n = 12 here).
template <int N>
double MaxRealEigenvalueEigen(const MatN<N>& X) {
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

/// The N of TUMBLEDOCK_RICCATI_FOR_EACH_SIZE.
#define TUMBLEDOCK_RICCATI_FOR_EACH_N(X) X(1) X(2) X(3) X(6) X(12)
/// Eigen's real Schur form is the heaviest template of the solvers to compile: instantiated in
/// every translation unit that finishes a solve, it was half of their compile time (issue 13).
/// It is instantiated once, in max_real_eigenvalue.cpp, for the N above (the same code, compiled
/// with the same flags; only called instead of possibly inlined). Any other N is instantiated
/// where it is used.
#define TUMBLEDOCK_RICCATI_DECLARE_MAX_REAL_EIGENVALUE_EIGEN(N) \
  extern template double MaxRealEigenvalueEigen<N>(const MatN<N>&);
TUMBLEDOCK_RICCATI_FOR_EACH_N(TUMBLEDOCK_RICCATI_DECLARE_MAX_REAL_EIGENVALUE_EIGEN)
#undef TUMBLEDOCK_RICCATI_DECLARE_MAX_REAL_EIGENVALUE_EIGEN

/// max Re λ(X) of a closed loop: eigenvalues-only Hessenberg QR (spectral_abscissa.h), Eigen's
/// real Schur form if that does not converge.
template <int N>
double MaxRealEigenvalue(const MatN<N>& X) {
  const double fast = SpectralAbscissa<N>(X);
  return std::isnan(fast) ? MaxRealEigenvalueEigen<N>(X) : fast;
}

/// max Re λ(X): LAPACK dgehrd (Hessenberg form) + dhseqr (JOB='E', COMPZ='N': eigenvalues
/// only, small-matrix double-shift QR dlahqr), workspaces on the stack. For comparison in
/// bench/riccati_bench.cpp; not used by the solvers.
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

/// Both residual measures from the term norms (see CareOptions).
inline Residuals ResidualsFromNorms(const CareTermNorms& n) {
  const double terms = 2.0 * n.PA + n.PGP;
  Residuals r;
  r.relative = n.residual / std::max({n.Q, kResidualFloorFraction * terms,
                                      std::numeric_limits<double>::min()});
  r.normalized = n.residual / std::max(n.Q + terms, std::numeric_limits<double>::min());
  return r;
}

/// The residual R(P) = AᵀP + PA − PGP + Q and its term norms; also returns A − G·P.
template <int N>
CareTermNorms ComputeResidualMatrix(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q,
                                    const MatN<N>& P, MatN<N>& residual, MatN<N>& A_closed) {
  MatN<N> PA;
  // lazyProduct: coefficient-based kernels; Eigen's GEMM path packs operands, which costs
  // more than the product itself at these sizes.
  PA.noalias() = P.lazyProduct(A);
  MatN<N> GP;
  GP.noalias() = G.lazyProduct(P);
  MatN<N> PGP;
  PGP.noalias() = P.lazyProduct(GP);
  A_closed = A - GP;
  residual = PA.transpose() + PA - PGP + Q;
  return CareTermNorms{residual.norm(), Q.norm(), PA.norm(), PGP.norm()};
}

/// The term norms of P; also returns A − G·P.
template <int N>
CareTermNorms ComputeTermNorms(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q,
                               const MatN<N>& P, MatN<N>& A_closed) {
  MatN<N> residual;
  return ComputeResidualMatrix<N>(A, G, Q, P, residual, A_closed);
}

template <int N>
Residuals ComputeResiduals(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q,
                           const MatN<N>& P, MatN<N>& A_closed) {
  return ResidualsFromNorms(ComputeTermNorms<N>(A, G, Q, P, A_closed));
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
/// This form takes the term norms and A − G·P of result.P already computed.
template <int N>
void FinishCare(const CareTermNorms& term_norms, const MatN<N>& A_closed,
                const CareOptions& options, CareResult<N>& result) {
  result.term_norms = term_norms;
  const Residuals r = ResidualsFromNorms(result.term_norms);
  result.relative_residual = r.relative;
  result.normalized_residual = r.normalized;
  result.max_closed_loop_real_part_is_bound = false;
  if (options.closed_loop_check == ClosedLoopCheck::kLyapunovCertificate) {
    const HurwitzCertificate certificate = CertifyHurwitz<N>(A_closed, result.P);
    result.max_closed_loop_real_part_is_bound = certificate.certified;
    result.max_closed_loop_real_part = certificate.max_real_part_bound;
  }
  if (!result.max_closed_loop_real_part_is_bound) {
    result.max_closed_loop_real_part = MaxRealEigenvalue<N>(A_closed);
  }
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

template <int N>
void FinishCare(const MatN<N>& A, const MatN<N>& G, const MatN<N>& Q, const CareOptions& options,
                CareResult<N>& result) {
  MatN<N> A_closed;
  const CareTermNorms term_norms = ComputeTermNorms<N>(A, G, Q, result.P, A_closed);
  FinishCare<N>(term_norms, A_closed, options, result);
}

}  // namespace tumbledock::riccati::internal
