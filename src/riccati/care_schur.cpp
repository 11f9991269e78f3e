/// Hamiltonian Schur method (Laub 1979) with scaling, on fixed-size storage.
///
///  1. ρ-scaling: P = ρ·P̃ turns the CARE into Aᵀ P̃ + P̃ A − P̃ (ρG) P̃ + Q/ρ = 0; with
///     ρ = √(‖Q‖_F / ‖G‖_F) both quadratic and constant terms have norm √(‖Q‖‖G‖).
///  2. Symplectic balancing (optional): H' = D⁻¹·H·D with D = diag(d, d⁻¹), d powers of 2
///     (so exact in floating point). D is symplectic-diagonal, H' stays Hamiltonian, with
///     A' = d⁻¹·A·d, G' = d⁻¹·G·d⁻¹, Q' = d·Q·d and P' = d·P·d. d_i balances the 1-norms of
///     (column i of A', column i of Q') against (row i of A', row i of G'), as LAPACK dgebal
///     does for an unstructured matrix (Benner 2000, "Symplectic balancing of Hamiltonian
///     matrices").
///  3. LAPACK dgees (LAPACKE_dgees_work, JOBVS = 'V', SORT = 'S', select Re λ < 0, workspace
///     on the stack): H' = U·T·Uᵀ with the stable eigenvalues leading.
///  4. Checks: no eigenvalue with |Re λ| ≤ tol·‖H'‖_F (else no stabilising solution), exactly
///     n selected (sdim = n), dgees info = 0.
///  5. [X1; X2] = U(:, 0:n): solve X1ᵀ·P'ᵀ = X2ᵀ (Eigen LU with partial pivoting, its
///     reciprocal condition estimate guards a singular X1), symmetrise, undo 2 and 1.
///  6. Newton (Kleinman) refinement (options.schur_refinement_steps): Lyapunov equation of
///     the closed loop by LAPACK dgees (n×n, unordered) + dtrsyl. Brings the residual of the
///     Schur P to the level of the doubling method (the Schur vectors carry O(ε·‖H‖) errors
///     that the subspace solve amplifies by cond(X1)).
#include <array>
#include <cmath>

#include <lapacke.h>

#include "riccati/care.h"
#include "riccati/care_internal.h"

namespace tumbledock::riccati {
namespace {

/// Symplectic balancing stops after this many sweeps (dgebal converges in a few).
constexpr int kMaxBalanceSweeps = 10;
/// Apply a scaling only if it reduces the row+column norm by 5% (dgebal's factor 0.95).
constexpr double kBalanceGain = 0.95;

lapack_logical SelectStable(const double* real_part, const double* /*imag_part*/) {
  return *real_part < 0.0 ? 1 : 0;
}

/// Powers of two d with A' = d⁻¹Ad, G' = d⁻¹Gd⁻¹, Q' = dQd balanced (see file comment).
template <int N>
Eigen::Matrix<double, N, 1> SymplecticBalance(const internal::MatN<N>& A,
                                              const internal::MatN<N>& G,
                                              const internal::MatN<N>& Q) {
  Eigen::Matrix<double, N, 1> d = Eigen::Matrix<double, N, 1>::Ones();
  for (int sweep = 0; sweep < kMaxBalanceSweeps; ++sweep) {
    bool changed = false;
    for (int i = 0; i < N; ++i) {
      double c = 0.0;  // grows with d_i
      double r = 0.0;  // shrinks with d_i
      for (int k = 0; k < N; ++k) {
        if (k != i) {
          c += std::abs(A(k, i)) * d(i) / d(k);
          r += std::abs(A(i, k)) * d(k) / d(i);
        }
        c += std::abs(Q(k, i)) * d(k) * d(i);
        r += std::abs(G(i, k)) / (d(k) * d(i));
      }
      if (c == 0.0 || r == 0.0 || !std::isfinite(c) || !std::isfinite(r)) continue;
      const double f = std::exp2(std::round(0.5 * std::log2(r / c)));
      if (f != 1.0 && c * f + r / f < kBalanceGain * (c + r)) {
        d(i) *= f;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return d;
}

/// R(P) = AᵀP + PA − PGP + Q and A − G·P.
template <int N>
internal::MatN<N> Residual(const internal::MatN<N>& A, const internal::MatN<N>& G,
                           const internal::MatN<N>& Q, const internal::MatN<N>& P,
                           internal::MatN<N>& A_closed) {
  internal::MatN<N> PA;
  PA.noalias() = P * A;
  internal::MatN<N> GP;
  GP.noalias() = G * P;
  A_closed = A - GP;
  internal::MatN<N> R = PA.transpose() + PA + Q;
  R.noalias() -= P * GP;
  return R;
}

/// One Newton (Kleinman) step P ← P + ΔP with (A − GP)ᵀΔP + ΔP(A − GP) = −R(P), solved by
/// the real Schur form A − GP = U·T·Uᵀ (LAPACK dgees, no ordering) and the triangular
/// Sylvester solver dtrsyl (Bartels–Stewart). Newton's residual is R(P + ΔP) = −ΔP·G·ΔP.
/// Keeps the step only if the residual norm decreases. Returns true if P changed.
template <int N>
bool NewtonRefine(const internal::MatN<N>& A, const internal::MatN<N>& G,
                  const internal::MatN<N>& Q, internal::MatN<N>& P) {
  using Mat = internal::MatN<N>;
  constexpr int kLwork = 40 * N;
  Mat A_closed;
  const Mat R0 = Residual<N>(A, G, Q, P, A_closed);
  Mat T = A_closed;
  Mat U;
  std::array<double, N> wr{};
  std::array<double, N> wi{};
  std::array<double, kLwork> work{};
  std::array<lapack_logical, N> bwork{};
  lapack_int sdim = 0;
  if (LAPACKE_dgees_work(LAPACK_COL_MAJOR, 'V', 'N', nullptr, N, T.data(), N, &sdim, wr.data(),
                         wi.data(), U.data(), N, work.data(), kLwork, bwork.data()) != 0) {
    return false;
  }
  Mat C;
  C.noalias() = U.transpose() * R0 * U;
  C = -C;
  double scale = 1.0;
  if (LAPACKE_dtrsyl_work(LAPACK_COL_MAJOR, 'T', 'N', 1, N, N, T.data(), N, T.data(), N,
                          C.data(), N, &scale) < 0 ||
      !(scale > 0.0)) {
    return false;
  }
  Mat dP;
  dP.noalias() = U * (C / scale) * U.transpose();
  const Mat P_new = P + 0.5 * (dP + dP.transpose());
  Mat unused;
  const Mat R1 = Residual<N>(A, G, Q, P_new, unused);
  if (!P_new.allFinite() || !(R1.norm() < R0.norm())) return false;
  P = P_new;
  return true;
}

}  // namespace

template <int N, int M>
CareResult<N> SolveCareSchur(const Eigen::Matrix<double, N, N>& A,
                             const Eigen::Matrix<double, N, M>& B,
                             const Eigen::Matrix<double, N, N>& Q,
                             const Eigen::Matrix<double, M, M>& R, const CareOptions& options) {
  using Mat = internal::MatN<N>;
  constexpr int kN2 = 2 * N;
  // dgees needs lwork ≥ 3·2n; more lets dgehrd use blocked code.
  constexpr int kLwork = kN2 * 40;

  CareResult<N> result;
  Mat G;
  Mat Q_sym;
  if (!internal::StartCare<N, M>(A, B, Q, R, CareMethod::kSchur, result, G, Q_sym)) {
    return result;
  }

  // 1. ρ-scaling.
  const double q_norm = Q_sym.norm();
  const double g_norm = G.norm();
  const double rho = (q_norm > 0.0 && g_norm > 0.0) ? std::sqrt(q_norm / g_norm) : 1.0;
  const Mat G_s = rho * G;
  const Mat Q_s = Q_sym / rho;

  // 2. Symplectic balancing.
  Eigen::Matrix<double, N, 1> d = Eigen::Matrix<double, N, 1>::Ones();
  if (options.schur_balance) d = SymplecticBalance<N>(A, G_s, Q_s);
  const Eigen::Matrix<double, N, 1> d_inv = d.cwiseInverse();
  const Mat A_b = d_inv.asDiagonal() * A * d.asDiagonal();
  const Mat G_b = d_inv.asDiagonal() * G_s * d_inv.asDiagonal();
  const Mat Q_b = d.asDiagonal() * Q_s * d.asDiagonal();

  using Map2n = Eigen::Map<Eigen::Matrix<double, kN2, kN2>>;
  std::array<double, kN2 * kN2> h_storage{};
  std::array<double, kN2 * kN2> u_storage{};
  Map2n H(h_storage.data());
  Map2n U(u_storage.data());
  H.template topLeftCorner<N, N>() = A_b;
  H.template topRightCorner<N, N>() = -G_b;
  H.template bottomLeftCorner<N, N>() = -Q_b;
  H.template bottomRightCorner<N, N>() = -A_b.transpose();
  const double h_norm = H.norm();

  // 3. Ordered real Schur form.
  std::array<double, kN2> wr{};
  std::array<double, kN2> wi{};
  std::array<double, kLwork> work{};
  std::array<lapack_logical, kN2> bwork{};
  lapack_int sdim = 0;
  const lapack_int info = LAPACKE_dgees_work(LAPACK_COL_MAJOR, 'V', 'S', SelectStable, kN2,
                                             H.data(), kN2, &sdim, wr.data(), wi.data(), U.data(),
                                             kN2, work.data(), kLwork, bwork.data());
  if (info != 0) {
    // info ≤ 2n: QR failed; 2n+1: reordering failed (ill-conditioned, close eigenvalues);
    // 2n+2: rounding moved eigenvalues across the axis after reordering.
    result.status = info <= kN2 ? CareStatus::kNotConverged : CareStatus::kNoStabilisingSolution;
    result.detail = info <= kN2 ? "dgees: QR algorithm failed"
                                : "dgees: eigenvalues too close to the imaginary axis to reorder";
    return result;
  }

  // 4. Spectral checks.
  double min_abs_real = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kN2; ++i) min_abs_real = std::min(min_abs_real, std::abs(wr[i]));
  if (!(min_abs_real > options.imaginary_axis_tolerance * h_norm)) {
    result.status = CareStatus::kNoStabilisingSolution;
    result.detail = "Hamiltonian has eigenvalues on or near the imaginary axis";
    return result;
  }
  if (sdim != N) {
    result.status = CareStatus::kNoStabilisingSolution;
    result.detail = "Hamiltonian does not have exactly n stable eigenvalues";
    return result;
  }

  // 5. P' = X2·X1⁻¹ via X1ᵀ·P'ᵀ = X2ᵀ.
  const Mat X1t = U.template topLeftCorner<N, N>().transpose();
  const Mat X2t = U.template bottomLeftCorner<N, N>().transpose();
  const Eigen::PartialPivLU<Mat> lu(X1t);
  if (!(lu.rcond() >= options.min_x1_rcond)) {
    result.status = CareStatus::kNoStabilisingSolution;
    result.detail = "stable invariant subspace has singular X1 (not stabilisable/detectable)";
    return result;
  }
  const Mat P_bt = lu.solve(X2t);
  const Mat P_b = 0.5 * (P_bt + P_bt.transpose());
  result.P = rho * (d_inv.asDiagonal() * P_b * d_inv.asDiagonal());

  // 6. Newton refinement on the original data.
  for (int step = 0; step < options.schur_refinement_steps; ++step) {
    if (!NewtonRefine<N>(A, G, Q_sym, result.P)) break;
  }

  internal::FinishCare<N>(A, G, Q_sym, options, result);
  return result;
}

#define TUMBLEDOCK_RICCATI_INSTANTIATE_SCHUR(N, M)                                      \
  template CareResult<N> SolveCareSchur<N, M>(                                          \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, N, M>&,           \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, M, M>&, const CareOptions&);
TUMBLEDOCK_RICCATI_FOR_EACH_SIZE(TUMBLEDOCK_RICCATI_INSTANTIATE_SCHUR)
#undef TUMBLEDOCK_RICCATI_INSTANTIATE_SCHUR

}  // namespace tumbledock::riccati
