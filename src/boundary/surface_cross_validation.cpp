// k-fold cross-validation of a boundary surface fit (surface_fit.h): folds by a seeded
// permutation, each predicted by a fit to the others; cv_rms = √(mean squared held-out error).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

#include "boundary/surface_fit_internal.h"

namespace tumbledock::boundary::internal {

void CrossValidate(const ModelData& m, const std::vector<std::vector<double>>& z,
                   const std::vector<double>& omega, const FitSettings& settings, SurfaceFit& out) {
  const SurfaceModelSpec& model = m.spec;
  const int P = m.Count();
  const int n = static_cast<int>(z.size());
  int k = settings.cv_folds;
  if (k < 2) {
    out.cv_message = "not requested";
    return;
  }
  k = std::min(k, n);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::mt19937_64 rng(settings.seed);  // its sequence is fixed by the standard
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
  }
  std::vector<int> fold(static_cast<std::size_t>(n));
  for (int p = 0; p < n; ++p) fold[static_cast<std::size_t>(order[static_cast<std::size_t>(p)])] = p % k;
  double cv_sum = 0.0;
  bool ok = true;
  for (int f = 0; f < k && ok; ++f) {
    std::vector<std::vector<double>> zt;
    std::vector<double> wt;
    for (int i = 0; i < n; ++i) {
      if (fold[static_cast<std::size_t>(i)] != f) {
        zt.push_back(z[static_cast<std::size_t>(i)]);
        wt.push_back(omega[static_cast<std::size_t>(i)]);
      }
    }
    if (static_cast<int>(zt.size()) < P) {
      ok = false;
      out.cv_message = "a training fold has " + std::to_string(zt.size()) + " points for " +
                       std::to_string(P) + " coefficients";
      break;
    }
    const CoreFit part = Solve(m, zt, wt, settings);
    for (int i = 0; i < n; ++i) {
      if (fold[static_cast<std::size_t>(i)] != f) continue;
      const double e = PredictSurface(model, part.theta, z[static_cast<std::size_t>(i)]) -
                       omega[static_cast<std::size_t>(i)];
      if (!std::isfinite(e)) {
        ok = false;
        out.cv_message = "a held-out point is outside the model's domain";
        break;
      }
      cv_sum += e * e;
    }
  }
  if (ok) {
    out.cv_rms = std::sqrt(cv_sum / n);
    out.cv_folds = k;
    out.cv_message = std::to_string(k) + "-fold, folds by a seeded permutation";
  }
}

}  // namespace tumbledock::boundary::internal
