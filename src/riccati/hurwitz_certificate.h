#pragma once
/// A sufficient certificate that a real n×n matrix A is Hurwitz (every Re λ < 0), from a
/// symmetric P (Lyapunov's theorem):
///     AᵀP + P·A = −M,   P ≻ 0,   M ≻ 0   ⇒   A Hurwitz,
/// because for A·v = λ·v (v ≠ 0): 2·Re λ·v*Pv = −v*Mv < 0 and v*Pv > 0. It also bounds the
/// spectral abscissa: Re λ = −v*Mv / (2·v*Pv) ≤ −λ_min(M) / (2·λ_max(P)).
///
/// Why: the stabilising CARE solution is such a P for its own closed loop A − G·P, with
/// M = Q + P·G·P − R(P) ≻ 0 whenever Q ≻ 0 (the SDRE weights). Two n×n Cholesky factorisations
/// and one product (≈ n³ flops) replace the eigenvalues-only QR iteration (≈ 10·n³ flops and
/// ≈ 2n square roots/divisions per sweep, 27 % of a warm SDRE solve). The certificate is a
/// proof, never a guess: when it is inconclusive (P or M not safely definite) the caller
/// computes the exact abscissa.
///
/// Rounding is accounted for, so that a certificate is a statement about the floating-point
/// matrices A and P themselves: M̂ = −fl(AᵀP + PA) differs from the exact M by at most
/// ‖E‖₂ ≤ 2·γ_{n+1}·‖P‖_F·‖A‖_F (γ_k = k·ε/(1 − k·ε), Higham, Accuracy and Stability, §3.5),
/// and a Cholesky factorisation that completes on X − τ·I in floating point is exact for
/// X − τ·I + F with ‖F‖₂ ≤ γ_{n+1}·trace(X − τ·I) (ibid., Thm 10.3). Definiteness is accepted
/// only after the shift τ that covers both, doubled.
/// Fixed size, no allocation, reentrant.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

namespace tumbledock::riccati::internal {

/// Safety factor on the rounding bounds above (they are already worst-case).
inline constexpr double kCertificateMarginFactor = 2.0;

/// Cholesky X − shift·I = L·Lᵀ (lower triangle of X read) into L, and 1/L(j,j) into
/// inverse_diagonal; false when a pivot is not positive and finite (X − shift·I not
/// numerically positive definite).
template <int N>
bool ShiftedCholesky(const Eigen::Matrix<double, N, N>& X, double shift,
                     Eigen::Matrix<double, N, N>& L, std::array<double, N>& inverse_diagonal) {
  for (int j = 0; j < N; ++j) {
    double d = X(j, j) - shift;
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double l_jj = std::sqrt(d);
    L(j, j) = l_jj;
    const double inverse = 1.0 / l_jj;
    inverse_diagonal[static_cast<std::size_t>(j)] = inverse;
    for (int i = j + 1; i < N; ++i) {
      double s = X(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inverse;
    }
  }
  return true;
}

/// ‖L⁻¹‖_F² of a lower-triangular L with positive diagonal, given 1/L(j,j) (forward
/// substitution column by column): 1/‖L⁻¹‖_F² ≤ λ_min(L·Lᵀ).
template <int N>
double InverseFrobeniusNormSquared(const Eigen::Matrix<double, N, N>& L,
                                   const std::array<double, N>& inverse_diagonal) {
  double sum = 0.0;
  std::array<double, N> x{};
  for (int c = 0; c < N; ++c) {  // x = L⁻¹·e_c, zero above c
    for (int i = c; i < N; ++i) {
      double s = i == c ? 1.0 : 0.0;
      for (int k = c; k < i; ++k) s -= L(i, k) * x[static_cast<std::size_t>(k)];
      x[static_cast<std::size_t>(i)] = s * inverse_diagonal[static_cast<std::size_t>(i)];
      sum += x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
    }
  }
  return sum;
}

struct HurwitzCertificate {
  bool certified = false;  ///< A is proved Hurwitz (false: inconclusive, not "unstable")
  /// When certified: an upper bound of max Re λ(A), −λ_min(M)/(2·λ_max(P)) with
  /// λ_min(M) ≥ 1/‖L_M⁻¹‖_F² and λ_max(P) ≤ ‖P‖_F [1/time]; NaN otherwise.
  double max_real_part_bound = std::numeric_limits<double>::quiet_NaN();
};

/// Tries to prove A Hurwitz with the Lyapunov function vᵀPv, P the symmetric matrix of
/// P_lower's lower triangle (the CARE solvers' P is symmetric; the proof needs exact symmetry).
template <int N>
HurwitzCertificate CertifyHurwitz(const Eigen::Matrix<double, N, N>& A,
                                  const Eigen::Matrix<double, N, N>& P_lower) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat P = P_lower.template selfadjointView<Eigen::Lower>();
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  constexpr double kGamma = (N + 1) * kEps / (1.0 - (N + 1) * kEps);
  HurwitzCertificate certificate;
  const double p_norm = P.norm();
  const double a_norm = A.norm();
  if (!(p_norm > 0.0) || !std::isfinite(p_norm) || !std::isfinite(a_norm)) return certificate;

  Mat L;
  std::array<double, N> inverse_diagonal{};
  const double p_shift = kCertificateMarginFactor * kGamma * std::abs(P.trace());
  if (!ShiftedCholesky<N>(P, p_shift, L, inverse_diagonal)) return certificate;

  Mat PA;
  PA.noalias() = P.lazyProduct(A);
  const Mat M = -(PA + PA.transpose());
  // Product rounding of M̂ plus the Cholesky backward error on M̂ (its trace bounds ‖L‖_F²).
  const double m_shift =
      kCertificateMarginFactor * (2.0 * kGamma * p_norm * a_norm + kGamma * std::abs(M.trace()));
  if (!ShiftedCholesky<N>(M, m_shift, L, inverse_diagonal)) return certificate;

  certificate.certified = true;
  certificate.max_real_part_bound =
      -0.5 / (InverseFrobeniusNormSquared<N>(L, inverse_diagonal) * p_norm);
  return certificate;
}

}  // namespace tumbledock::riccati::internal
