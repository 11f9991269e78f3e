// Subset simulation (analysis/reliability.h) against closed forms: a linear limit state in
// standard normal variables, P_f = Φ(−β), for β = 3 … 4.5; its reported coefficient of variation
// against the spread over repetitions; a nonlinear (series-system) limit state against a large
// crude campaign; and the same numbers for any thread count.
#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>

#include "analysis/reliability.h"

namespace tumbledock::analysis {
namespace {

double Phi(double x) { return boost::math::cdf(boost::math::normal(), x); }
double PhiInverse(double u) { return boost::math::quantile(boost::math::normal(), u); }

/// y = a·z/|a| with z = Φ⁻¹(u): standard normal whatever a, so P(y > β) = Φ(−β).
UnitModel LinearLimitState(int dimensions) {
  UnitModel m;
  for (int j = 0; j < dimensions; ++j) m.inputs.push_back("z" + std::to_string(j));
  m.outputs = {"y"};
  m.evaluate = [dimensions](const std::vector<double>& u) {
    double y = 0.0, norm = 0.0;
    for (int j = 0; j < dimensions; ++j) {
      const double a = 1.0 + j;  // unequal weights: no coordinate is special
      y += a * PhiInverse(u[static_cast<std::size_t>(j)]);
      norm += a * a;
    }
    return std::vector<double>{y / std::sqrt(norm)};
  };
  return m;
}

ReliabilitySettings Settings(long n) {
  ReliabilitySettings s;
  s.samples_per_level = n;
  s.crude_comparison = false;
  return s;
}

// P̂_f of subset simulation is close to log-normal with σ_ln ≈ CV (a product of level estimates),
// so |ln(P̂/P)| ≤ 3·CV holds with probability ≈ 0.997 at each β; the seed is fixed (deterministic).
TEST(SubsetSimulation, LinearLimitStateMatchesPhiOfMinusBeta) {
  for (const double beta : {3.0, 3.5, 4.0, 4.5}) {
    const ReliabilityResult r =
        EstimateExceedanceProbability(LinearLimitState(4), beta, Settings(2000), 20261223, {});
    const double exact = Phi(-beta);
    SCOPED_TRACE("beta " + std::to_string(beta));
    EXPECT_TRUE(r.reached_threshold);
    EXPECT_GT(r.coefficient_of_variation, 0.0);
    EXPECT_LT(r.coefficient_of_variation, 0.5);
    EXPECT_LE(std::abs(std::log(r.probability / exact)), 3.0 * r.coefficient_of_variation)
        << "P̂ " << r.probability << " exact " << exact << " CV " << r.coefficient_of_variation;
    // Levels: thresholds increase to β, each conditional probability ≈ p₀ but the last.
    ASSERT_GE(r.levels.size(), 2u);
    EXPECT_DOUBLE_EQ(r.levels.back().threshold, beta);
    for (std::size_t k = 1; k < r.levels.size(); ++k) {
      EXPECT_GT(r.levels[k].threshold, r.levels[k - 1].threshold);
    }
    // The most likely failure point lies beyond the design point's distance β (it is in the
    // failure domain y > β, whose nearest point is at |z| = β) and not far beyond it.
    ASSERT_FALSE(r.most_likely_failures.empty());
    EXPECT_GE(r.most_likely_failures.front().distance, beta - 1e-9);
    EXPECT_LT(r.most_likely_failures.front().distance, beta + 1.0);
    EXPECT_GT(r.most_likely_failures.front().value, beta);
    for (std::size_t k = 1; k < r.most_likely_failures.size(); ++k) {
      EXPECT_NE(r.most_likely_failures[k].u, r.most_likely_failures[k - 1].u) << "distinct";
      EXPECT_GE(r.most_likely_failures[k].distance, r.most_likely_failures[k - 1].distance);
    }
  }
}

// The reported CV is an estimate of the estimator's spread: over 40 independent repetitions the
// empirical relative standard deviation must agree with the mean reported CV. (This caught
// OpenTURNS 1.20 chains that never moved, block = N: empirical CV 1.15 against 0.40 reported.) The chains'
// correlation makes the Au–Beck CV approximate; a factor 1.6 either way is what the estimate
// promises (its own sampling error over 40 repetitions is ≈ 11 %, so 1.6 is ≥ 4 such errors).
TEST(SubsetSimulation, ReportedCoefficientOfVariationMatchesRepetitions) {
  const double beta = 3.5;
  const int repetitions = 40;
  std::vector<double> p;
  double cv_sum = 0.0;
  for (int k = 0; k < repetitions; ++k) {
    const ReliabilityResult r = EstimateExceedanceProbability(LinearLimitState(3), beta,
                                                              Settings(500), 1000 + k, {});
    p.push_back(r.probability);
    cv_sum += r.coefficient_of_variation;
  }
  const double mean = std::accumulate(p.begin(), p.end(), 0.0) / repetitions;
  double var = 0.0;
  for (double x : p) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / (repetitions - 1));
  const double empirical_cv = sd / mean;
  const double reported_cv = cv_sum / repetitions;
  EXPECT_LT(empirical_cv, 1.6 * reported_cv) << "empirical " << empirical_cv << " reported " << reported_cv;
  EXPECT_GT(empirical_cv, reported_cv / 1.6) << "empirical " << empirical_cv << " reported " << reported_cv;
  // Unbiased to within 3 standard errors of the mean.
  EXPECT_LE(std::abs(mean - Phi(-beta)), 3.0 * sd / std::sqrt(repetitions));
}

// A series system of two linear limit states, y = max(z₀, (z₀ + 2z₁)/√5): no closed form used,
// checked against a crude campaign of 2·10⁶ samples (CV ≈ 2 % at P ≈ 2e-3); the two must agree
// within 3 combined standard deviations.
TEST(SubsetSimulation, SeriesSystemMatchesALargeCrudeCampaign) {
  UnitModel m;
  m.inputs = {"z0", "z1"};
  m.outputs = {"y"};
  m.evaluate = [](const std::vector<double>& u) {
    const double z0 = PhiInverse(u[0]), z1 = PhiInverse(u[1]);
    return std::vector<double>{std::max(z0, (z0 + 2.0 * z1) / std::sqrt(5.0))};
  };
  const double t = 3.0;
  const ReliabilityResult ss = EstimateExceedanceProbability(m, t, Settings(4000), 7, {});
  const CrudeEstimate big = EstimateExceedanceByCrudeSampling(m, t, 2000000, 100000, 8, {}, nullptr);
  ASSERT_TRUE(big.coefficient_of_variation.has_value());
  const double p_crude = big.interval.estimate;
  const double sd = std::hypot(ss.probability * ss.coefficient_of_variation,
                               p_crude * *big.coefficient_of_variation);
  EXPECT_LE(std::abs(ss.probability - p_crude), 3.0 * sd)
      << "subset " << ss.probability << " crude " << p_crude;
  // Exact for the union of two half-spaces at distance 3 (Φ(−3) each) lies between the larger and
  // the sum: a sanity bound that does not depend on either estimator.
  EXPECT_GT(p_crude, Phi(-t));
  EXPECT_LT(p_crude, 2.0 * Phi(-t));
}

// Crude comparison of the same cost: its sample count is the subset's, and at β = 4 (P ≈ 3e-5,
// 1000 per level) the variance reduction is large (a crude campaign of ≈ 4000 samples has a CV
// ≈ 2.8 at that P, subset simulation ≈ 0.3).
TEST(SubsetSimulation, CrudeComparisonOfTheSameCost) {
  ReliabilitySettings s = Settings(1000);
  s.crude_comparison = true;
  const ReliabilityResult r = EstimateExceedanceProbability(LinearLimitState(2), 4.0, s, 3, {});
  ASSERT_TRUE(r.crude.has_value());
  EXPECT_GE(r.crude->samples, r.simulations);
  EXPECT_LT(r.crude->samples, r.simulations + s.samples_per_level);
  ASSERT_TRUE(r.variance_reduction.has_value());
  EXPECT_GT(*r.variance_reduction, 20.0);
  EXPECT_LE(r.crude->interval.lower, Phi(-4.0));
  EXPECT_GE(r.crude->interval.upper, Phi(-4.0));
}

TEST(SubsetSimulation, SameNumbersForAnyThreadCount) {
  ModelRunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  ReliabilitySettings s = Settings(500);
  s.crude_comparison = true;
  const ReliabilityResult a = EstimateExceedanceProbability(LinearLimitState(3), 3.5, s, 11, one);
  const ReliabilityResult b = EstimateExceedanceProbability(LinearLimitState(3), 3.5, s, 11, two);
  EXPECT_EQ(a.probability, b.probability);
  EXPECT_EQ(a.coefficient_of_variation, b.coefficient_of_variation);
  EXPECT_EQ(a.simulations, b.simulations);
  EXPECT_EQ(a.crude->failures, b.crude->failures);
  ASSERT_EQ(a.most_likely_failures.size(), b.most_likely_failures.size());
  EXPECT_EQ(a.most_likely_failures.front().u, b.most_likely_failures.front().u);
}

TEST(SubsetSimulation, RefusesSettingsOutOfRange) {
  ReliabilitySettings s = Settings(1000);
  s.conditional_probability = 0.7;
  EXPECT_THROW(EstimateExceedanceProbability(LinearLimitState(2), 3.0, s, 1, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tumbledock::analysis
