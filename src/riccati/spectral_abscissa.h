#pragma once
/// Spectral abscissa max Re λ(X) of a small fixed-size real matrix, eigenvalues only.
///
/// Why our own: every CARE solve reports the largest real part of its closed-loop spectrum,
/// and Eigen's RealSchur (which updates the whole quasi-triangular T although only the
/// eigenvalues are wanted, through dynamic-size Householder blocks) cost as much as the
/// doubling iteration itself (≈ 12 µs for n = 12, ≈ 2.5 µs for n = 6 here). This is the
/// classic eigenvalues-only path of EISPACK (elmhes + hqr; Wilkinson & Reinsch 1971, also
/// LAPACK dlahqr with WANTT = WANTZ = false):
///  1. reduction to upper Hessenberg form by stabilised elementary similarity transforms
///     (Gaussian elimination with row/column interchanges);
///  2. Francis double-shift QR sweeps restricted to the active window, deflating when a
///     subdiagonal entry is negligible against its diagonal neighbours (|h| ≤ ε·(|a| + |b|)),
///     ad hoc shifts after 10 and 20 stalled sweeps.
/// Returns NaN if some eigenvalue needs more than kMaxSweepsPerEigenvalue sweeps (the caller
/// then uses Eigen's RealSchur). No allocation. Checked against Eigen's EigenSolver in
/// tests/riccati/spectral_abscissa_test.cpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace tumbledock::riccati::internal {

inline constexpr int kMaxSweepsPerEigenvalue = 30;
/// Reflector vectors with 1-norm in this range are used unscaled (squares stay normal).
inline constexpr double kSafeMin = 1e-150;
inline constexpr double kSafeMax = 1e150;

/// a ← a Hessenberg matrix similar to a (elimination with pivoting), entries below the first
/// subdiagonal set to zero.
template <int N>
void ReduceToHessenberg(Eigen::Matrix<double, N, N>& a) {
  for (int m = 1; m < N - 1; ++m) {
    double x = 0.0;
    int pivot = m;
    for (int j = m; j < N; ++j) {
      if (std::abs(a(j, m - 1)) > std::abs(x)) {
        x = a(j, m - 1);
        pivot = j;
      }
    }
    if (pivot != m) {
      a.row(pivot).swap(a.row(m));
      a.col(pivot).swap(a.col(m));
    }
    if (x == 0.0) continue;
    for (int i = m + 1; i < N; ++i) {
      const double y = a(i, m - 1) / x;
      if (y == 0.0) continue;
      a.row(i) -= y * a.row(m);  // column m − 1 of row i becomes (numerically) zero
      a.col(m) += y * a.col(i);
    }
  }
  for (int j = 0; j < N; ++j) {
    for (int i = j + 2; i < N; ++i) a(i, j) = 0.0;
  }
}

/// max Re λ(X); NaN when the QR sweeps do not converge.
template <int N>
double SpectralAbscissa(const Eigen::Matrix<double, N, N>& X) {
  if constexpr (N == 1) {
    return X(0, 0);
  } else {
    constexpr double kEps = std::numeric_limits<double>::epsilon();
    Eigen::Matrix<double, N, N> a = X;
    ReduceToHessenberg<N>(a);
    double anorm = 0.0;
    for (int j = 0; j < N; ++j) {
      for (int i = 0; i <= std::min(j + 1, N - 1); ++i) anorm += std::abs(a(i, j));
    }
    double max_real = -std::numeric_limits<double>::infinity();
    if (!std::isfinite(anorm)) return std::numeric_limits<double>::quiet_NaN();
    if (anorm == 0.0) return 0.0;

    int nn = N - 1;   // last row of the active window
    double t = 0.0;   // accumulated ad hoc shift
    double p = 0.0, q = 0.0, r = 0.0, s = 0.0, w = 0.0, x = 0.0, y = 0.0, z = 0.0;
    while (nn >= 0) {
      int its = 0;
      int l = 0;
      do {
        // Start l of the active window: the lowest negligible subdiagonal entry.
        for (l = nn; l >= 1; --l) {
          s = std::abs(a(l - 1, l - 1)) + std::abs(a(l, l));
          if (s == 0.0) s = anorm;
          if (std::abs(a(l, l - 1)) <= kEps * s) {
            a(l, l - 1) = 0.0;
            break;
          }
        }
        x = a(nn, nn);
        if (l == nn) {  // one real eigenvalue deflated
          max_real = std::max(max_real, x + t);
          --nn;
        } else {
          y = a(nn - 1, nn - 1);
          w = a(nn, nn - 1) * a(nn - 1, nn);
          if (l == nn - 1) {  // a 2×2 block deflated: its eigenvalues
            p = 0.5 * (y - x);
            q = p * p + w;
            z = std::sqrt(std::abs(q));
            x += t;
            if (q >= 0.0) {  // real pair x + p ± z
              z = p + std::copysign(z, p);
              const double first = x + z;
              const double second = z != 0.0 ? x - w / z : x + z;
              max_real = std::max({max_real, first, second});
            } else {  // complex pair x + p ± i·z
              max_real = std::max(max_real, x + p);
            }
            nn -= 2;
          } else {
            if (its == kMaxSweepsPerEigenvalue) return std::numeric_limits<double>::quiet_NaN();
            if (its == 10 || its == 20) {  // ad hoc shift
              t += x;
              for (int i = 0; i <= nn; ++i) a(i, i) -= x;
              s = std::abs(a(nn, nn - 1)) + std::abs(a(nn - 1, nn - 2));
              x = y = 0.75 * s;
              w = -0.4375 * s * s;
            }
            ++its;
            // Two consecutive small subdiagonal entries: where the sweep starts (m).
            int m = nn - 2;
            for (; m >= l; --m) {
              z = a(m, m);
              r = x - z;
              s = y - z;
              p = (r * s - w) / a(m + 1, m) + a(m, m + 1);
              q = a(m + 1, m + 1) - z - r - s;
              r = a(m + 2, m + 1);
              s = std::abs(p) + std::abs(q) + std::abs(r);
              const double inv_s = 1.0 / s;  // divisions dominate the sweep: one reciprocal
              p *= inv_s;
              q *= inv_s;
              r *= inv_s;
              if (m == l) break;
              const double u = std::abs(a(m, m - 1)) * (std::abs(q) + std::abs(r));
              const double v =
                  std::abs(p) * (std::abs(a(m - 1, m - 1)) + std::abs(z) + std::abs(a(m + 1, m + 1)));
              if (u <= kEps * v) break;
            }
            for (int i = m + 2; i <= nn; ++i) {
              a(i, i - 2) = 0.0;
              if (i != m + 2) a(i, i - 3) = 0.0;
            }
            // Double-shift QR sweep on rows/columns l..nn (bulge chase by 3×3 reflectors).
            for (int k = m; k <= nn - 1; ++k) {
              if (k != m) {
                p = a(k, k - 1);
                q = a(k + 1, k - 1);
                r = k != nn - 1 ? a(k + 2, k - 1) : 0.0;
                // The reflector depends on the direction of (p, q, r) only; EISPACK scales it by
                // x = |p| + |q| + |r| so that p² + q² + r² cannot overflow or underflow. Inside
                // [kSafeMin, kSafeMax] it cannot anyway: skip that division (x = 1).
                x = std::abs(p) + std::abs(q) + std::abs(r);
                if (x != 0.0 && !(x >= kSafeMin && x <= kSafeMax)) {
                  const double inv_x = 1.0 / x;
                  p *= inv_x;
                  q *= inv_x;
                  r *= inv_x;
                } else if (x != 0.0) {
                  x = 1.0;
                }
              }
              s = std::copysign(std::sqrt(p * p + q * q + r * r), p);
              if (s == 0.0) continue;
              if (k == m) {
                if (l != m) a(k, k - 1) = -a(k, k - 1);
              } else {
                a(k, k - 1) = -s * x;
              }
              p += s;
              const double inv_s = 1.0 / s;
              const double inv_p = 1.0 / p;
              x = p * inv_s;
              y = q * inv_s;
              z = r * inv_s;
              q *= inv_p;
              r *= inv_p;
              for (int j = k; j <= nn; ++j) {  // rows k..k+2
                p = a(k, j) + q * a(k + 1, j);
                if (k != nn - 1) {
                  p += r * a(k + 2, j);
                  a(k + 2, j) -= p * z;
                }
                a(k + 1, j) -= p * y;
                a(k, j) -= p * x;
              }
              const int i_max = std::min(nn, k + 3);
              for (int i = l; i <= i_max; ++i) {  // columns k..k+2
                p = x * a(i, k) + y * a(i, k + 1);
                if (k != nn - 1) {
                  p += z * a(i, k + 2);
                  a(i, k + 2) -= p * r;
                }
                a(i, k + 1) -= p * q;
                a(i, k) -= p;
              }
            }
          }
        }
      } while (nn >= 0 && l < nn - 1);
    }
    return max_real;
  }
}

}  // namespace tumbledock::riccati::internal
