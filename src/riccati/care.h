#pragma once
/// Continuous-time algebraic Riccati equation (CARE), n states, m inputs:
///     AᵀP + PA − P·B·R⁻¹·Bᵀ·P + Q = 0,
/// stabilising solution P = Pᵀ ⪰ 0 with A − B·R⁻¹·Bᵀ·P Hurwitz.
/// Requires (A, B) stabilisable, (Q, A) detectable, Q = Qᵀ ⪰ 0, R = Rᵀ ≻ 0.
/// "No stabilising solution" is a result (status), never an exception and never a silent
/// wrong P. Nothing here knows about spacecraft.
///
/// Notation: G = B·R⁻¹·Bᵀ (formed as Wᵀ·W with W = L⁻¹·Bᵀ, R = L·Lᵀ Cholesky, so G = Gᵀ ⪰ 0),
/// Hamiltonian H = [A, −G; −Q, −Aᵀ] (2n×2n). A stabilising solution exists iff H has no
/// eigenvalue on the imaginary axis and its n-dimensional stable invariant subspace
/// span[X1; X2] has X1 invertible; then P = X2·X1⁻¹. H has exactly n (not 2n) eigenvalues
/// with Re λ < 0: its spectrum is symmetric about the imaginary axis.
///
/// Methods (docs/riccati.md):
///  * Schur: H is scaled (P = ρ·P̃ balances ‖Q‖ and ‖G‖; optionally a symplectic diagonal
///    similarity diag(D, D⁻¹) balances rows/columns), LAPACK `dgees` (LAPACKE_dgees_work,
///    caller-provided workspace, no allocation) computes the real Schur form ordered with
///    Re λ < 0 first, X1ᵀ·P̃ᵀ = X2ᵀ is solved by LU with partial pivoting (Eigen), P is
///    symmetrised and unscaled. The closed-loop spectrum is the selected part of the Schur form.
///  * Doubling (SDA-1, Chu/Fan/Lin 2005): Cayley transform with shift γ > 0,
///      A_γ = A − γI,  V = A_γ + G·A_γ⁻ᵀ·Q,
///      E₀ = I + 2γ·V⁻¹,  G₀ = 2γ·A_γ⁻¹·G·V⁻ᵀ,  H₀ = 2γ·V⁻ᵀ·Q·A_γ⁻¹,
///      E_{k+1} = E_k (I + G_k H_k)⁻¹ E_k,
///      G_{k+1} = G_k + E_k (I + G_k H_k)⁻¹ G_k E_kᵀ,
///      H_{k+1} = H_k + E_kᵀ H_k (I + G_k H_k)⁻¹ E_k  →  P (quadratically),
///    all fixed-size Eigen (Gauss–Jordan with partial pivoting, coefficient-based products),
///    no LAPACK, no allocation.
///  * Warm start (simplified Newton–Kleinman from a guess P₀, e.g. the previous control
///    step's P; n ≤ kMaxWarmStartStates): with the Lyapunov operator of the guess' closed loop
///    A₀ = A − G·P₀ factorised once (symmetric_lyapunov.h),
///      P_{k+1} = P_k + ΔP_k,   A₀ᵀ·ΔP_k + ΔP_k·A₀ = −R(P_k).
///    Newton's method would re-form the operator at every P_k; keeping A₀ costs one
///    factorisation for all steps and converges linearly with a rate ∝ ‖P_k − P₀‖, which is
///    tiny when P₀ is close (≈ 1e-4 per SDRE step). Stops when the predicted remaining change
///    is below warm_start_tolerance. The converged P solves the CARE; that it is the
///    stabilising one is checked (Hurwitz closed loop) as for every method.
///  * Block split: exactly block-diagonal (A, B, Q, R) with leading blocks n/2 × m/2 are
///    solved as two independent CAREs (recursively), P = diag(P1, P2); a guess is split too.
/// Diagnostics for every solve: relative residual (see CareOptions::residual_tolerance) and
/// max Re λ(A − G·P) of the returned P (eigenvalues-only Hessenberg QR of the n×n closed
/// loop, spectral_abscissa.h), or, with ClosedLoopCheck::kLyapunovCertificate, a Lyapunov
/// proof that A − G·P is Hurwitz and a bound of that maximum (hurwitz_certificate.h).
/// Thread safety: all functions are reentrant (no static state).
#include <Eigen/Dense>

namespace tumbledock::riccati {

enum class CareStatus {
  kSuccess,                ///< P stabilising, residual below tolerance
  kNoStabilisingSolution,  ///< Hamiltonian has eigenvalues on/near the imaginary axis, or Y singular
  kNotConverged,           ///< an iterative method hit its iteration limit, diverged or reached
                           ///< a non-stabilising solution (fast path; or dgees QR failure)
  kResidualTooLarge,       ///< a P was found but its residual exceeds the tolerance
  kInvalidInput,           ///< non-finite entries, R not positive definite, ...
};

enum class CareMethod {
  kSchur,       ///< ordered real Schur form of the Hamiltonian (LAPACK dgees), P = X·Y⁻¹
  kDoubling,    ///< structure-preserving doubling algorithm (SDA), fixed-size Eigen
  kBlockSplit,  ///< block-diagonal problem split into independent smaller CAREs
  kWarmStart,   ///< simplified Newton–Kleinman from a guess (the previous step's P)
};

/// How FinishCare establishes that the closed loop A − G·P is Hurwitz (every method's last check).
enum class ClosedLoopCheck {
  /// The exact spectral abscissa max Re λ (eigenvalues-only QR, spectral_abscissa.h); reported.
  kSpectralAbscissa,
  /// The CARE's own Lyapunov identity (A − GP)ᵀP + P(A − GP) = −(Q + PGP − R(P)): P ≻ 0 and
  /// that right-hand side ≻ 0 prove the closed loop Hurwitz (hurwitz_certificate.h, rounding
  /// accounted for) at ≈ 1/5 of the cost; only when that is inconclusive (e.g. Q singular) the
  /// exact abscissa. The same accept/reject decisions for every P that is not at the rounding
  /// edge of stability, but max_closed_loop_real_part is then an upper bound (see CareResult).
  kLyapunovCertificate,
};

/// Largest n for which a guess is used: the Lyapunov operator on symmetric n×n matrices is
/// n(n+1)/2 square (21 for n = 6; for n = 12 its 78³/3 factorisation costs more than doubling).
inline constexpr int kMaxWarmStartStates = 6;

const char* ToString(CareStatus status);
const char* ToString(CareMethod method);

struct CareOptions {
  /// Accept a solution when ‖AᵀP+PA−PBR⁻¹BᵀP+Q‖_F / max(‖Q‖_F, floor) is below this, where
  /// floor = 1e-8·(2‖PA‖_F + ‖PGP‖_F) only matters for Q ≈ 0 (no division by zero) ...
  double residual_tolerance = 1e-10;
  /// ... or when the residual is at the rounding level of the equation's terms,
  /// ‖R(P)‖_F / (‖Q‖_F + 2‖PA‖_F + ‖PGP‖_F) ≤ this (a backward error: P solves exactly a CARE
  /// whose terms are perturbed by this relative amount). Needed because ‖R(P)‖/‖Q‖ of the
  /// correctly rounded P is ≈ ε·(2‖A‖‖P‖ + ‖G‖‖P‖²)/‖Q‖, which exceeds 1e-10 for large ‖P‖
  /// (e.g. the SDRE weights R_F = 100 give ‖P‖ ≈ 1e4–1e5: docs/riccati.md). 0 disables it.
  double normalized_residual_tolerance = 1e-12;
  /// Doubling stops when the relative change of its iterate falls below this (or, once
  /// quadratic convergence is visible, when the predicted next change does).
  double doubling_tolerance = 1e-14;
  int max_doubling_iterations = 60;
  bool allow_fast_path = true;    ///< try SDA first, fall back to Schur on failure
  bool allow_warm_start = true;   ///< use a guess when one is given (else it is ignored)
  /// Warm start stops when its relative change ‖ΔP‖_F/‖P‖_F, or the remaining change
  /// predicted from the observed contraction rate c (‖ΔP‖·c/(1 − c)), is below this.
  double warm_start_tolerance = 1e-14;
  /// Warm-start steps before giving up (then doubling, then Schur).
  int max_warm_start_steps = 8;
  bool allow_block_split = true;  ///< split exactly block-diagonal problems
  /// Size of the leading diagonal block for block splitting (0: detect automatically).
  /// Only split_size == n/2 (with m/2 inputs) is supported; other values disable splitting.
  int split_size = 0;
  /// Cayley shift γ > 0 of the doubling method [1/s] (0: automatic, γ = geometric mean of
  /// |λ(H)| = |det H|^(1/2n), clipped to [1e-6, 1]·‖H‖_F, with a norm fallback).
  double doubling_shift = 0.0;
  /// Schur: eigenvalues with |Re λ| ≤ this·‖H‖_F count as on the imaginary axis (no
  /// stabilising solution). Rounding moves a double eigenvalue on the axis by ≈ √ε·‖H‖.
  double imaginary_axis_tolerance = 1e-8;
  /// Schur: X1 with reciprocal condition estimate below this counts as singular.
  double min_x1_rcond = 1e-13;
  bool schur_balance = false;  ///< Schur: symplectic diagonal balancing of H (measured: no gain on SDRE data)
  /// Schur: Newton (Kleinman) refinement steps of P, each solving the Lyapunov equation
  /// (A − GP)ᵀ·ΔP + ΔP·(A − GP) = −R(P) by LAPACK dgees + dtrsyl; a step is kept only if it
  /// lowers the residual.
  int schur_refinement_steps = 1;
  /// How the closed loop is checked (and what max_closed_loop_real_part reports).
  ClosedLoopCheck closed_loop_check = ClosedLoopCheck::kSpectralAbscissa;
};

/// Frobenius norms of the CARE's terms at the returned P: R(P) = AᵀP + PA − PGP + Q. Both
/// residual measures are made of them (CareOptions), and the halves of a block split combine
/// exactly: the whole problem's norms are the root sum of squares of the halves'.
struct CareTermNorms {
  double residual = 0.0;  ///< ‖R(P)‖_F
  double Q = 0.0;         ///< ‖Q‖_F
  double PA = 0.0;        ///< ‖P·A‖_F
  double PGP = 0.0;       ///< ‖P·G·P‖_F
};

template <int N>
struct CareResult {
  Eigen::Matrix<double, N, N> P = Eigen::Matrix<double, N, N>::Zero();
  CareStatus status = CareStatus::kInvalidInput;
  CareMethod method = CareMethod::kSchur;  ///< method that produced P
  bool fell_back = false;                  ///< the fast path failed and Schur was used
  double relative_residual = 0.0;          ///< as defined in CareOptions
  double normalized_residual = 0.0;        ///< as defined in CareOptions
  CareTermNorms term_norms;                ///< what both residuals are made of
  /// Iterations spent: doubling iterations plus warm-start steps, also those of a method that
  /// failed before the one that produced P (0: Schur only).
  int iterations = 0;
  bool warm_start_rejected = false;  ///< a guess was given but did not converge (any part)
  double max_closed_loop_real_part = 0.0;  ///< max Re λ(A − B·R⁻¹·Bᵀ·P) [1/s], or an upper
                                           ///< bound of it when the next flag is set
  /// max_closed_loop_real_part is the Lyapunov certificate's bound −λ_min(M)/(2λ_max(P)) ≥ the
  /// exact value (ClosedLoopCheck::kLyapunovCertificate; for a split problem: in either half).
  bool max_closed_loop_real_part_is_bound = false;
  double doubling_shift = 0.0;             ///< γ used by the doubling method (0 otherwise) [1/s]
  const char* detail = "";                 ///< why it stopped or failed (static string)
  bool ok() const { return status == CareStatus::kSuccess; }
};

/// Hamiltonian Schur method (LAPACK dgebal-style scaling + dgees with stable selection).
template <int N, int M>
CareResult<N> SolveCareSchur(const Eigen::Matrix<double, N, N>& A,
                             const Eigen::Matrix<double, N, M>& B,
                             const Eigen::Matrix<double, N, N>& Q,
                             const Eigen::Matrix<double, M, M>& R, const CareOptions& options = {});

/// Structure-preserving doubling (no fallback: returns its own status).
template <int N, int M>
CareResult<N> SolveCareDoubling(const Eigen::Matrix<double, N, N>& A,
                                const Eigen::Matrix<double, N, M>& B,
                                const Eigen::Matrix<double, N, N>& Q,
                                const Eigen::Matrix<double, M, M>& R,
                                const CareOptions& options = {});

/// Simplified Newton–Kleinman from the guess P_guess (no fallback: returns its own status;
/// kNotConverged when the guess is not finite, its Lyapunov operator is singular, the steps
/// do not contract, or the result is not stabilising). Any n, but meant for n ≤
/// kMaxWarmStartStates.
template <int N, int M>
CareResult<N> SolveCareWarmStart(const Eigen::Matrix<double, N, N>& A,
                                 const Eigen::Matrix<double, N, M>& B,
                                 const Eigen::Matrix<double, N, N>& Q,
                                 const Eigen::Matrix<double, M, M>& R,
                                 const Eigen::Matrix<double, N, N>& P_guess,
                                 const CareOptions& options = {});

/// The SDRE entry point: block split when exact; then the warm start from `P_guess` when one
/// is given (and n ≤ kMaxWarmStartStates), else or if that fails the doubling fast path, each
/// checked by its residual and falling back to the Schur method.
template <int N, int M>
CareResult<N> SolveCare(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, M>& B,
                        const Eigen::Matrix<double, N, N>& Q, const Eigen::Matrix<double, M, M>& R,
                        const CareOptions& options = {},
                        const Eigen::Matrix<double, N, N>* P_guess = nullptr);

}  // namespace tumbledock::riccati
