/// Warm start of the CARE from a guess P₀ (the previous SDRE step's P): simplified
/// Newton–Kleinman with the Lyapunov operator of A₀ = A − G·P₀ factorised once,
///     P_{k+1} = P_k + ΔP_k,   A₀ᵀ·ΔP_k + ΔP_k·A₀ = −R(P_k),   R(P) = AᵀP + PA − PGP + Q.
/// Newton's method (Kleinman 1968) uses A_k = A − G·P_k; with A₀ instead the error
/// contracts by ≈ 2‖L₀⁻¹‖·‖G‖·‖P_k − P₀‖ per step instead of quadratically, which for
/// consecutive SDRE steps (the controller's extrapolated guess is ≈ 6e-5 of ‖P‖ off in the
/// nominal run) is 2–3 steps to rounding, each a pair of triangular solves and the residual
/// the method has to compute anyway.
/// When the observed rate exceeds kRefactoriseRate (a far guess) the operator is re-formed at
/// the current iterate, i.e. a Newton step (Shamanskii's variant of Newton's method).
/// Safeguards: the guess must be finite, L₀ not (nearly) singular, every step must contract
/// (‖ΔP_k‖ ≤ kMaxContraction·‖ΔP_{k−1}‖) and the result pass the residual and Hurwitz checks
/// of FinishCare, else kNotConverged and SolveCare moves on to doubling. A small residual and
/// a Hurwitz closed loop identify the stabilising solution (it is unique), so a guess can make
/// the method fail but never return another solution.
#include <cmath>
#include <limits>

#include "riccati/care.h"
#include "riccati/care_internal.h"
#include "riccati/symmetric_lyapunov.h"

namespace tumbledock::riccati {
namespace {

/// L₀ whose LU pivot ratio is below this is treated as singular (A₀ has eigenvalues with
/// λ_i + λ_j ≈ 0: the guess is not stabilising, or barely).
constexpr double kMinOperatorPivotRatio = 1e-12;
/// A step must be at most this fraction of the previous one (linear convergence at a useful
/// rate), except at the rounding level, where the change stops shrinking.
constexpr double kMaxContraction = 0.5;
/// An observed contraction rate above this re-forms the operator at the current iterate (a
/// Newton step). The chord rate stays ≈ κ·‖P − P₀‖ for all steps while Newton's shrinks with
/// the error; a re-formed operator costs ≈ 3 chord steps, which it saves once the rate is
/// above ≈ 1e-2 (e.g. a 1e-2 guess: 8 chord steps to 1e-14, 5 with one re-forming).
constexpr double kRefactoriseRate = 1e-2;
/// Relative changes at or below this are rounding noise of R(P) mapped through L₀⁻¹: a step
/// that no longer contracts there has converged (when the residual test passes too).
constexpr double kRoundingChange = 1e-12;

}  // namespace

template <int N, int M>
CareResult<N> SolveCareWarmStart(const Eigen::Matrix<double, N, N>& A,
                                 const Eigen::Matrix<double, N, M>& B,
                                 const Eigen::Matrix<double, N, N>& Q,
                                 const Eigen::Matrix<double, M, M>& R,
                                 const Eigen::Matrix<double, N, N>& P_guess,
                                 const CareOptions& options) {
  using Mat = internal::MatN<N>;
  CareResult<N> result;
  Mat G;
  Mat Q_sym;
  if (!internal::StartCare<N, M>(A, B, Q, R, CareMethod::kWarmStart, result, G, Q_sym)) {
    return result;
  }
  result.status = CareStatus::kNotConverged;
  if (!P_guess.allFinite()) {
    result.detail = "warm start: guess not finite";
    return result;
  }
  Mat P = 0.5 * (P_guess + P_guess.transpose());
  Mat residual;
  Mat A_closed;
  CareTermNorms norms = internal::ComputeResidualMatrix<N>(A, G, Q_sym, P, residual, A_closed);
  internal::SymmetricLyapunovOperator<N> lyapunov(A_closed);
  if (!(lyapunov.pivot_ratio() >= kMinOperatorPivotRatio)) {
    result.detail = "warm start: Lyapunov operator of the guess' closed loop singular";
    return result;
  }

  double previous_change = std::numeric_limits<double>::infinity();
  bool converged = false;
  for (int k = 1; k <= options.max_warm_start_steps; ++k) {
    const Mat step = lyapunov.Solve(-residual);
    P += step;
    norms = internal::ComputeResidualMatrix<N>(A, G, Q_sym, P, residual, A_closed);
    result.iterations = k;
    const double p_norm = P.norm();
    const double change = step.norm() / p_norm;
    if (!std::isfinite(change) || !std::isfinite(norms.residual)) {
      result.detail = "warm start: iterate not finite";
      return result;
    }
    const internal::Residuals r = internal::ResidualsFromNorms(norms);
    const bool residual_ok =
        internal::ResidualAccepted(r.relative, r.normalized, options);
    const bool contracting = change <= kMaxContraction * previous_change;
    // Linear convergence with rate c = change/previous: the rest of the series is c/(1 − c)
    // times this step. After the first step with an operator c is unknown; c ≤
    // kMaxContraction bounds the rest by the step itself.
    const bool rate_known = std::isfinite(previous_change);
    const double rate = rate_known ? change / previous_change : kMaxContraction;
    const double remaining = contracting ? change * rate / (1.0 - rate) : change;
    if (residual_ok && (change <= options.warm_start_tolerance ||
                        remaining <= options.warm_start_tolerance ||
                        (!contracting && change <= kRoundingChange))) {
      converged = true;
      break;
    }
    if (!contracting) {
      result.detail = "warm start: steps do not contract (guess too far)";
      return result;
    }
    previous_change = change;
    if (rate_known && rate > kRefactoriseRate) {
      // Slow contraction (a far guess): re-form the operator at the current P, which makes the
      // next step a full Newton step (quadratic from here on).
      lyapunov = internal::SymmetricLyapunovOperator<N>(A_closed);
      if (!(lyapunov.pivot_ratio() >= kMinOperatorPivotRatio)) {
        result.detail = "warm start: Lyapunov operator of an iterate's closed loop singular";
        return result;
      }
      previous_change = std::numeric_limits<double>::infinity();
    }
  }
  if (!converged) {
    result.detail = "warm start hit max_warm_start_steps";
    return result;
  }
  result.P = P;
  internal::FinishCare<N>(norms, A_closed, options, result);
  if (result.status == CareStatus::kNoStabilisingSolution) {
    result.status = CareStatus::kNotConverged;
    result.detail = "warm start converged to a non-stabilising solution";
  }
  return result;
}

#define TUMBLEDOCK_RICCATI_INSTANTIATE_WARM_START(N, M)                                  \
  template CareResult<N> SolveCareWarmStart<N, M>(                                       \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, N, M>&,            \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, M, M>&,            \
      const Eigen::Matrix<double, N, N>&, const CareOptions&);
TUMBLEDOCK_RICCATI_FOR_EACH_SIZE(TUMBLEDOCK_RICCATI_INSTANTIATE_WARM_START)
#undef TUMBLEDOCK_RICCATI_INSTANTIATE_WARM_START

}  // namespace tumbledock::riccati
