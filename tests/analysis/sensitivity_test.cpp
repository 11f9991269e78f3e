// Sobol' indices (analysis/sensitivity.h) against closed forms: the Ishigami function (the field's
// standard test, indices known analytically) with every estimator, and an additive linear model
// (S_j = S_Tj = c_j² σ_j² / Σ c_k² σ_k²).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/sensitivity.h"
#include "core/constants.h"

namespace tumbledock::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Ishigami, y = sin x₁ + a sin² x₂ + b x₃⁴ sin x₁, x_j uniform on [−π, π]; a = 7, b = 0.1.
UnitModel Ishigami() {
  UnitModel m;
  m.inputs = {"x1", "x2", "x3"};
  m.outputs = {"y"};
  m.evaluate = [](const std::vector<double>& u) {
    const double x1 = -kPi + 2 * kPi * u[0], x2 = -kPi + 2 * kPi * u[1], x3 = -kPi + 2 * kPi * u[2];
    return std::vector<double>{std::sin(x1) + 7.0 * std::pow(std::sin(x2), 2) +
                               0.1 * std::pow(x3, 4) * std::sin(x1)};
  };
  return m;
}

struct Exact {
  double first[3];
  double total[3];
};
/// The analytic indices (Ishigami & Homma 1990; Sobol' & Levitan 1999).
Exact IshigamiIndices() {
  const double a = 7.0, b = 0.1, p4 = std::pow(kPi, 4), p8 = std::pow(kPi, 8);
  const double v1 = 0.5 * std::pow(1.0 + b * p4 / 5.0, 2);
  const double v2 = a * a / 8.0;
  const double v13 = b * b * p8 * (1.0 / 18.0 - 1.0 / 50.0);
  const double v = v1 + v2 + v13;
  return {{v1 / v, v2 / v, 0.0}, {(v1 + v13) / v, v2 / v, v13 / v}};
}

// N = 20000 base samples: the estimators' standard deviation is ≈ 0.01 there; a bias-free
// estimator is within 4 bootstrap standard deviations (half the 95 % interval / 1.96) of the truth,
// and the bootstrap interval widened by that much holds it.
TEST(SobolIndices, IshigamiMatchesTheAnalyticIndicesWithEveryEstimator) {
  const Exact exact = IshigamiIndices();
  for (SobolEstimator e : {SobolEstimator::kSaltelli, SobolEstimator::kJansen,
                           SobolEstimator::kMartinez, SobolEstimator::kMauntzKucherenko}) {
    SensitivitySettings s;
    s.base_samples = 20000;
    s.estimator = e;
    s.bootstrap = 100;
    const SensitivityResult r = EstimateSobolIndices(Ishigami(), s, 5, {});
    SCOPED_TRACE(ToString(e));
    ASSERT_EQ(r.outputs.size(), 1u);
    EXPECT_EQ(r.simulations, 20000 * 5);
    const OutputSensitivity& o = r.outputs[0];
    ASSERT_TRUE(o.defined);
    for (int j = 0; j < 3; ++j) {
      const SobolIndex& f = o.first[static_cast<std::size_t>(j)];
      const SobolIndex& t = o.total[static_cast<std::size_t>(j)];
      const double sd_f = std::max((f.upper - f.lower) / (2 * 1.96), 1e-3);
      const double sd_t = std::max((t.upper - t.lower) / (2 * 1.96), 1e-3);
      EXPECT_NEAR(f.value, exact.first[j], 4 * sd_f) << "S_" << j + 1;
      EXPECT_NEAR(t.value, exact.total[j], 4 * sd_t) << "S_T" << j + 1;
      EXPECT_LT(sd_f, 0.03);
      EXPECT_LT(sd_t, 0.03);
      EXPECT_LE(f.lower, f.value);
      EXPECT_GE(f.upper, f.value);
    }
  }
}

TEST(SobolIndices, AdditiveLinearModelSplitsTheVariance) {
  UnitModel m;
  m.inputs = {"a", "b", "c"};
  m.outputs = {"y", "constant"};
  m.evaluate = [](const std::vector<double>& u) {
    return std::vector<double>{1.0 * u[0] + 2.0 * u[1] + 3.0 * u[2], 4.0};
  };
  SensitivitySettings s;
  s.base_samples = 20000;
  s.bootstrap = 50;
  const SensitivityResult r = EstimateSobolIndices(m, s, 9, {});
  const double c[3] = {1.0, 2.0, 3.0};
  for (int j = 0; j < 3; ++j) {
    const double exact = c[j] * c[j] / 14.0;  // equal variances (uniforms): c_j² / Σ c²
    EXPECT_NEAR(r.outputs[0].first[static_cast<std::size_t>(j)].value, exact, 0.03);
    EXPECT_NEAR(r.outputs[0].total[static_cast<std::size_t>(j)].value, exact, 0.03);
  }
  EXPECT_NEAR(r.outputs[0].mean, 3.0, 0.02);  // E y = (1 + 2 + 3)/2
  // A constant output has no variance to split: undefined, not NaN.
  EXPECT_FALSE(r.outputs[1].defined);  // 4.0 exactly; the CLI test has a censored capture time
  EXPECT_TRUE(r.outputs[1].first.empty());
}

TEST(SobolIndices, SameNumbersForAnyThreadCount) {
  SensitivitySettings s;
  s.base_samples = 500;
  s.bootstrap = 20;
  ModelRunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const SensitivityResult a = EstimateSobolIndices(Ishigami(), s, 3, one);
  const SensitivityResult b = EstimateSobolIndices(Ishigami(), s, 3, two);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(a.outputs[0].first[j].value, b.outputs[0].first[j].value);
    EXPECT_EQ(a.outputs[0].total[j].upper, b.outputs[0].total[j].upper);
  }
}

}  // namespace
}  // namespace tumbledock::analysis
