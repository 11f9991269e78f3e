#pragma once
/// The Lyapunov operator L(X) = AᵀX + XA on symmetric n×n X, as a K×K matrix acting on the
/// K = n(n+1)/2 independent entries of X (vech: X(p,q), p ≤ q, column by column), factorised
/// once by LU with partial pivoting so that L(X) = C can be solved for many right-hand sides.
/// Why the Kronecker form and not Bartels–Stewart: for n ≤ 6 (K ≤ 21) one K³/3 factorisation
/// costs less than the real Schur form with vectors that Bartels–Stewart needs, and a repeated
/// solve is a pair of triangular substitutions (K² each). L is singular iff A has eigenvalues
/// λ_i + λ_j = 0; the pivot ratio flags (nearly) singular L.
/// Fixed size, no allocation, reentrant.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Dense>

namespace tumbledock::riccati::internal {

template <int N>
class SymmetricLyapunovOperator {
 public:
  static constexpr int kUnknowns = N * (N + 1) / 2;
  using Mat = Eigen::Matrix<double, N, N>;

  /// Builds and factorises L for this A. pivot_ratio() tells how well it went.
  explicit SymmetricLyapunovOperator(const Mat& A) {
    // Column u of L is vech(S + Sᵀ) with S = Aᵀ·E_u, E_u the symmetric unit matrix of entry
    // (p, q): S has column q equal to row p of A and column p equal to row q of A (p ≠ q), so
    // column u has ≤ 2n nonzeros, scattered here (S(i,c) lands in vech entry (min, max) of
    // (i, c); on the diagonal S(c,c) + S(c,c)ᵀ counts twice).
    lu_.setZero();
    int u = 0;
    for (int q = 0; q < N; ++q) {
      for (int p = 0; p <= q; ++p, ++u) {
        for (int i = 0; i < N; ++i) {
          lu_(Vech(i, q), u) += (i == q ? 2.0 : 1.0) * A(p, i);
          if (p != q) lu_(Vech(i, p), u) += (i == p ? 2.0 : 1.0) * A(q, i);
        }
      }
    }
    Factorise();
  }

  /// min|u_kk| / max|u_kk| of the LU factors: 0 if L is singular or not finite.
  double pivot_ratio() const { return pivot_ratio_; }

  /// The symmetric X with AᵀX + XA = C (C symmetric; only its upper triangle is read).
  /// Meaningful only when pivot_ratio() > 0.
  Mat Solve(const Mat& C) const {
    // Plain loops on the row-major factors: at K ≤ 21 the per-call overhead of Eigen's
    // dynamic-length segment dot products cost more than the arithmetic (measured).
    std::array<double, kUnknowns> x;
    int u = 0;
    for (int q = 0; q < N; ++q) {
      for (int p = 0; p <= q; ++p, ++u) x[static_cast<std::size_t>(u)] = C(p, q);
    }
    for (int k = 0; k < kUnknowns; ++k) {
      std::swap(x[static_cast<std::size_t>(k)],
                x[static_cast<std::size_t>(pivots_[static_cast<std::size_t>(k)])]);
    }
    const double* lu = lu_.data();
    ForwardSubstitute(lu, x.data());
    for (int k = kUnknowns - 1; k >= 0; --k) {  // U back substitution
      const double* row = lu + k * kUnknowns;
      double sum = 0.0;
      for (int j = k + 1; j < kUnknowns; ++j) sum += row[j] * x[static_cast<std::size_t>(j)];
      x[static_cast<std::size_t>(k)] =
          (x[static_cast<std::size_t>(k)] - sum) * inverse_diagonal_[static_cast<std::size_t>(k)];
    }
    Mat X;
    u = 0;
    for (int q = 0; q < N; ++q) {
      for (int p = 0; p <= q; ++p, ++u) {
        X(p, q) = x[static_cast<std::size_t>(u)];
        X(q, p) = x[static_cast<std::size_t>(u)];
      }
    }
    return X;
  }

 private:
  /// Index of entry (i, j) = (j, i) in vech order (column by column, upper triangle).
  static constexpr int Vech(int i, int j) {
    return i <= j ? j * (j + 1) / 2 + i : i * (i + 1) / 2 + j;
  }

  /// x ← L⁻¹·x, L the unit lower factor: x_k −= Σ_{j<k} l_kj·x_j, each sum accumulated from 0 in
  /// increasing j. Four rows at a time: their sums over j < k (the unknowns already final) are
  /// four independent chains instead of one (the solve was bound by the latency of one chain of
  /// additions), then each row adds the terms of the rows above it in the group, still in
  /// increasing j: every sum is the same sequence of roundings as row by row, bit for bit.
  static void ForwardSubstitute(const double* lu, double* x) {
    // Row 0 has nothing to subtract; rows 1 .. kGrouped − 1 go in groups of four.
    constexpr int kGrouped = 1 + (kUnknowns - 1) / 4 * 4;
    for (int k = 1; k < kGrouped; k += 4) {
      const double* r0 = lu + k * kUnknowns;
      const double* r1 = r0 + kUnknowns;
      const double* r2 = r1 + kUnknowns;
      const double* r3 = r2 + kUnknowns;
      double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
      for (int j = 0; j < k; ++j) {
        const double xj = x[j];
        s0 += r0[j] * xj;
        s1 += r1[j] * xj;
        s2 += r2[j] * xj;
        s3 += r3[j] * xj;
      }
      x[k] -= s0;
      s1 += r1[k] * x[k];
      s2 += r2[k] * x[k];
      s3 += r3[k] * x[k];
      x[k + 1] -= s1;
      s2 += r2[k + 1] * x[k + 1];
      s3 += r3[k + 1] * x[k + 1];
      x[k + 2] -= s2;
      s3 += r3[k + 2] * x[k + 2];
      x[k + 3] -= s3;
    }
    for (int k = kGrouped; k < kUnknowns; ++k) {
      const double* row = lu + k * kUnknowns;
      double sum = 0.0;
      for (int j = 0; j < k; ++j) sum += row[j] * x[j];
      x[k] -= sum;
    }
  }

  /// In-place LU with partial pivoting, row-major so that each row update is one contiguous
  /// (vectorised) loop over the trailing columns.
  void Factorise() {
    double min_pivot = std::numeric_limits<double>::infinity();
    double max_pivot = 0.0;
    for (int k = 0; k < kUnknowns; ++k) {
      int p = k;
      double best = std::abs(lu_(k, k));
      for (int i = k + 1; i < kUnknowns; ++i) {
        const double a = std::abs(lu_(i, k));
        if (a > best) {
          best = a;
          p = i;
        }
      }
      pivots_[static_cast<std::size_t>(k)] = p;
      if (!(best > 0.0) || !std::isfinite(best)) {
        pivot_ratio_ = 0.0;
        return;
      }
      min_pivot = std::min(min_pivot, best);
      max_pivot = std::max(max_pivot, best);
      if (p != k) lu_.row(k).swap(lu_.row(p));
      const double inverse_pivot = 1.0 / lu_(k, k);
      inverse_diagonal_[static_cast<std::size_t>(k)] = inverse_pivot;
      // Plain loops over distinct rows (restrict: no alias check): Eigen's dynamic-length
      // tail segments paid alignment peeling per row for ≤ 20 entries. Same operations.
      const double* __restrict pivot_row = lu_.data() + k * kUnknowns;
      for (int i = k + 1; i < kUnknowns; ++i) {
        double* __restrict row = lu_.data() + i * kUnknowns;
        const double l = row[k] * inverse_pivot;
        row[k] = l;
        if (l == 0.0) continue;
        for (int j = k + 1; j < kUnknowns; ++j) row[j] -= l * pivot_row[j];
      }
    }
    pivot_ratio_ = min_pivot / max_pivot;
  }

  Eigen::Matrix<double, kUnknowns, kUnknowns, Eigen::RowMajor> lu_;
  std::array<int, kUnknowns> pivots_{};
  std::array<double, kUnknowns> inverse_diagonal_{};
  double pivot_ratio_ = 0.0;
};

}  // namespace tumbledock::riccati::internal
