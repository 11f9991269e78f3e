/// Structure-preserving doubling algorithm SDA-1 for the CARE (Chu, Fan, Lin, "A
/// structure-preserving doubling algorithm for continuous-time algebraic Riccati
/// equations", Linear Algebra Appl. 396 (2005) 55–80), all on fixed-size Eigen matrices.
///
/// The Cayley transform with shift γ > 0 maps the stable eigenvalues λ of H to
/// μ = (λ + γ)/(λ − γ), |μ| < 1, and the CARE to a DARE in standard symplectic form:
///     A_γ = A − γI,  V = A_γ + G·A_γ⁻ᵀ·Q,
///     E₀ = I + 2γ·V⁻¹,  G₀ = 2γ·A_γ⁻¹·G·V⁻ᵀ,  H₀ = 2γ·V⁻ᵀ·Q·A_γ⁻¹   (G₀, H₀ symmetric ⪰ 0),
/// and the doubling step (T = I + G_k·H_k, nonsingular since G_k, H_k ⪰ 0)
///     E_{k+1} = E_k·T⁻¹·E_k,  G_{k+1} = G_k + E_k·T⁻¹·G_k·E_kᵀ,  H_{k+1} = H_k + E_kᵀ·H_k·T⁻¹·E_k
/// squares the transformed spectrum: ‖H_k − P‖ = O(ρ^(2^k)), ρ = max |μ| over the stable λ.
/// Implementation: one Gauss–Jordan elimination of T gives Y1 = T⁻¹E, Y2 = T⁻¹G (symmetric), then
///     E⁺ = E·Y1,  G⁺ = G + E·Y2·Eᵀ,  H⁺ = H + Eᵀ·(H·Y1).
/// Stops when ‖H⁺ − H‖_F ≤ doubling_tolerance·‖H⁺‖_F, or when quadratic convergence predicts
/// that the next change would be below it (saves the last, confirming iteration).
///
/// Shift: ρ is smallest when γ is near the geometric mean of the |λ| (for real λ in [a, b]
/// the optimum is √(ab)); the geometric mean of all 2n |λ(H)| is |det H|^(1/2n) (n×n
/// Cholesky work when Q ≻ 0, else one 2n×2n elimination), clipped to [1e-6, 1]·‖H‖_F. On
/// the SDRE instances it needs within one iteration of the best γ of a scan. If A_γ or V is
/// nearly singular γ is doubled (≤ 3 times).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "riccati/care.h"
#include "riccati/care_internal.h"

namespace tumbledock::riccati {
namespace {

/// A_γ or V whose elimination pivot ratio min|u_kk|/max|u_kk| is below this is treated as
/// singular. A heuristic, cheaper than a condition estimate: a tiny pivot flags a (nearly)
/// singular matrix, but an ill-conditioned one can have unremarkable pivots; what guards the
/// result is the final residual and Hurwitz check (and the Schur fallback behind it).
constexpr double kMinShiftPivotRatio = 1e-12;
/// Shift retries (γ doubled each time) when A_γ or V is nearly singular.
constexpr int kMaxShiftRetries = 3;
/// Automatic γ is clipped to [kMinShiftFraction, 1]·‖H‖_F.
constexpr double kMinShiftFraction = 1e-6;
/// An iterate this large (relative to ‖Q‖ + 1) is treated as divergence.
constexpr double kDivergenceNorm = 1e150;
/// The predicted-change stop is used only once the relative change is below this.
constexpr double kQuadraticRegimeChange = 1e-8;

/// log|det H| by Gaussian elimination with partial pivoting on the 2n×2n H (plain loops on a
/// stack array: only the pivots are needed). Returns false if H is singular.
template <int N>
bool LogAbsDetHamiltonian(const internal::MatN<N>& A, const internal::MatN<N>& G,
                          const internal::MatN<N>& Q, double& log_det) {
  constexpr int kN2 = 2 * N;
  std::array<double, kN2 * kN2> h{};  // column-major
  const auto at = [&h](int i, int j) -> double& {
    return h[static_cast<std::size_t>(i + kN2 * j)];
  };
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      at(i, j) = A(i, j);
      at(i, j + N) = -G(i, j);
      at(i + N, j) = -Q(i, j);
      at(i + N, j + N) = -A(j, i);
    }
  }
  log_det = 0.0;
  for (int k = 0; k < kN2; ++k) {
    int pivot = k;
    for (int i = k + 1; i < kN2; ++i) {
      if (std::abs(at(i, k)) > std::abs(at(pivot, k))) pivot = i;
    }
    const double u = at(pivot, k);
    if (!(std::abs(u) > 0.0) || !std::isfinite(u)) return false;
    log_det += std::log(std::abs(u));
    if (pivot != k) {
      for (int j = k; j < kN2; ++j) std::swap(at(k, j), at(pivot, j));
    }
    for (int i = k + 1; i < kN2; ++i) at(i, k) /= u;
    for (int j = k + 1; j < kN2; ++j) {
      const double ukj = at(k, j);
      if (ukj == 0.0) continue;
      for (int i = k + 1; i < kN2; ++i) at(i, j) -= at(i, k) * ukj;
    }
  }
  return true;
}

/// Geometric mean of |λ(H)|, |det H|^(1/2n). With Q ≻ 0 it costs n×n work only:
/// H·J = [G, A; Aᵀ, −Q] (J = [0 I; −I 0], det J = 1), and by the Schur complement of −Q,
/// |det H| = det Q · det(G + A·Q⁻¹·Aᵀ). Otherwise one 2n×2n elimination.
template <int N>
double AutomaticShift(const internal::MatN<N>& A, const internal::MatN<N>& G,
                      const internal::MatN<N>& Q) {
  using Mat = internal::MatN<N>;
  constexpr int kN2 = 2 * N;
  const double a_norm = A.norm();
  const double h_norm =
      std::sqrt(2.0 * a_norm * a_norm + G.squaredNorm() + Q.squaredNorm());
  double log_det = 0.0;
  bool det_ok = false;
  const Eigen::LLT<Mat> llt_q(Q);
  if (llt_q.info() == Eigen::Success) {
    Mat W = A.transpose();
    llt_q.matrixL().solveInPlace(W);  // L⁻¹·Aᵀ, so A·Q⁻¹·Aᵀ = Wᵀ·W
    Mat S = G;
    S.noalias() += W.transpose() * W;
    const Eigen::LLT<Mat> llt_s(S);
    if (llt_s.info() == Eigen::Success) {
      const Eigen::Matrix<double, N, 1> lq = llt_q.matrixLLT().diagonal();
      const Eigen::Matrix<double, N, 1> ls = llt_s.matrixLLT().diagonal();
      log_det = 2.0 * (lq.array().log().sum() + ls.array().log().sum());
      det_ok = std::isfinite(log_det);
    }
  }
  if (!det_ok) det_ok = LogAbsDetHamiltonian<N>(A, G, Q, log_det);
  // det H = 0 means an eigenvalue at 0 (no stabilising solution anyway): any γ will do.
  double gamma = det_ok ? std::exp(log_det / kN2) : h_norm / kN2;
  if (!(gamma > 0.0) || !std::isfinite(gamma)) gamma = 1.0;
  if (h_norm > 0.0 && std::isfinite(h_norm)) {
    gamma = std::clamp(gamma, kMinShiftFraction * h_norm, h_norm);
  }
  return gamma;
}

}  // namespace

template <int N, int M>
CareResult<N> SolveCareDoubling(const Eigen::Matrix<double, N, N>& A,
                                const Eigen::Matrix<double, N, M>& B,
                                const Eigen::Matrix<double, N, N>& Q,
                                const Eigen::Matrix<double, M, M>& R,
                                const CareOptions& options) {
  using Mat = internal::MatN<N>;
  CareResult<N> result;
  Mat G;
  Mat Q_sym;
  if (!internal::StartCare<N, M>(A, B, Q, R, CareMethod::kDoubling, result, G, Q_sym)) {
    return result;
  }
  const Mat I = Mat::Identity();

  // Cayley transform: one Gauss–Jordan elimination of A_γ with [G | I] gives A_γ⁻¹·G and A_γ⁻¹,
  // one of V with [I | (A_γ⁻¹·G)ᵀ] gives V⁻¹ and G₀/2γ; Z = A_γ⁻ᵀ·Q and H₀ follow by products.
  double gamma = options.doubling_shift > 0.0 ? options.doubling_shift
                                              : AutomaticShift<N>(A, G, Q_sym);
  Mat E;
  Mat Gk;
  Mat Hk;
  bool transformed = false;
  for (int attempt = 0; attempt <= kMaxShiftRetries && !transformed; ++attempt, gamma *= 2.0) {
    const Mat A_gamma = A - gamma * I;
    Eigen::Matrix<double, N, 2 * N> a_rhs;
    a_rhs << G, I;
    if (!(internal::GaussJordanSolveInPlace<N, 2 * N>(A_gamma, a_rhs) >= kMinShiftPivotRatio)) {
      continue;
    }
    const Mat Y = a_rhs.template leftCols<N>();        // A_γ⁻¹·G
    const Mat A_gamma_inv = a_rhs.template rightCols<N>();
    Mat Z;                                              // A_γ⁻ᵀ·Q
    Z.noalias() = A_gamma_inv.transpose().lazyProduct(Q_sym);
    Mat V = A_gamma;
    V.noalias() += G.lazyProduct(Z);
    Eigen::Matrix<double, N, 2 * N> v_rhs;
    v_rhs << I, Y.transpose();
    if (!(internal::GaussJordanSolveInPlace<N, 2 * N>(V, v_rhs) >= kMinShiftPivotRatio)) {
      continue;
    }
    const Mat V_inv = v_rhs.template leftCols<N>();
    E = I + 2.0 * gamma * V_inv;
    const Mat G0 = 2.0 * gamma * v_rhs.template rightCols<N>();  // 2γ·V⁻¹·G·A_γ⁻ᵀ
    Mat ZV;                                                        // (V⁻ᵀ·Q·A_γ⁻¹)ᵀ = Z·V⁻¹
    ZV.noalias() = Z.lazyProduct(V_inv);
    Gk = 0.5 * (G0 + G0.transpose());
    Hk = gamma * (ZV + ZV.transpose());
    transformed = E.allFinite() && Gk.allFinite() && Hk.allFinite();
    if (transformed) result.doubling_shift = gamma;
  }
  if (!transformed) {
    result.status = CareStatus::kNotConverged;
    result.detail = "Cayley transform singular for every tried shift";
    return result;
  }

  // Doubling. The increments of G and H are symmetric in exact arithmetic; their symmetric
  // parts are added, so G_k and H_k stay exactly symmetric. Products are coefficient-based
  // (lazyProduct: no operand packing, which dominates at n ≤ 12) and the two solves with T
  // share one Gauss–Jordan elimination.
  const double divergence_norm = kDivergenceNorm * (1.0 + Q_sym.norm());
  bool converged = false;
  double previous_change = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, N, 2 * N> y;  // [T⁻¹·E | T⁻¹·G]
  for (int k = 1; k <= options.max_doubling_iterations; ++k) {
    Mat T = I;
    T.noalias() += Gk.lazyProduct(Hk);
    y << E, Gk;
    if (!(internal::GaussJordanSolveInPlace<N, 2 * N>(T, y) > 0.0)) {
      result.status = CareStatus::kNotConverged;
      result.detail = "doubling: I + G_k·H_k singular";
      return result;
    }
    const auto Y1 = y.template leftCols<N>();   // T⁻¹·E
    const auto Y2 = y.template rightCols<N>();  // T⁻¹·G (symmetric)
    Mat HY1;
    HY1.noalias() = Hk.lazyProduct(Y1);
    Mat EY2;
    EY2.noalias() = E.lazyProduct(Y2);
    Mat dH_full;
    dH_full.noalias() = E.transpose().lazyProduct(HY1);
    Mat dG_full;
    dG_full.noalias() = EY2.lazyProduct(E.transpose());
    Mat E_next;
    E_next.noalias() = E.lazyProduct(Y1);
    E = E_next;
    const Mat dH = 0.5 * (dH_full + dH_full.transpose());
    Hk += dH;
    Gk += 0.5 * (dG_full + dG_full.transpose());
    result.iterations = k;
    const double h_norm = Hk.norm();
    const double change = dH.norm() / h_norm;
    if (!std::isfinite(h_norm) || !std::isfinite(change) || !Gk.allFinite() ||
        h_norm > divergence_norm) {
      result.status = CareStatus::kNotConverged;
      result.detail = "doubling iterate not finite or diverging";
      return result;
    }
    // Quadratic convergence: change_k ≈ c·μ^(2^k), so the next change is predicted as
    // change_k³ / change_{k−1}²; stop when it is below the tolerance too, once the
    // quadratic regime is visible (change_k ≤ change_{k−1}^1.5, squared: no pow) and the change
    // is small.
    const double predicted_next =
        change * change * change / (previous_change * previous_change);
    if (change <= options.doubling_tolerance ||
        (change <= kQuadraticRegimeChange &&
         change * change <= previous_change * previous_change * previous_change &&
         predicted_next <= options.doubling_tolerance)) {
      converged = true;
      break;
    }
    previous_change = change;
  }
  result.P = Hk;
  if (!converged) {
    internal::FinishCare<N>(A, G, Q_sym, options, result);
    result.status = CareStatus::kNotConverged;
    result.detail = "doubling hit max_doubling_iterations";
    return result;
  }
  internal::FinishCare<N>(A, G, Q_sym, options, result);
  if (result.status == CareStatus::kNoStabilisingSolution) {
    // SDA converges to the stabilising solution only if (A, B) is stabilisable and (Q, A)
    // detectable; otherwise it may reach another solution although a stabilising one exists.
    result.status = CareStatus::kNotConverged;
    result.detail = "doubling converged to a non-stabilising solution";
  }
  return result;
}

#define TUMBLEDOCK_RICCATI_INSTANTIATE_DOUBLING(N, M)                                   \
  template CareResult<N> SolveCareDoubling<N, M>(                                       \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, N, M>&,           \
      const Eigen::Matrix<double, N, N>&, const Eigen::Matrix<double, M, M>&, const CareOptions&);
TUMBLEDOCK_RICCATI_FOR_EACH_SIZE(TUMBLEDOCK_RICCATI_INSTANTIATE_DOUBLING)
#undef TUMBLEDOCK_RICCATI_INSTANTIATE_DOUBLING

}  // namespace tumbledock::riccati
