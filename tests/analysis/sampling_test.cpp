// Samplers cover their ranges with their stated properties; the statistics match closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "analysis/sampling.h"
#include "analysis/statistics.h"

namespace tumbledock::analysis {
namespace {

/// Closed-form checks of double arithmetic: a few ulps of the values involved.
constexpr double kTight = 1e-12;
/// Published Clopper–Pearson bounds are quoted to 4 decimals.
constexpr double kTable = 5e-5;

CampaignDesign Design(Sampling sampling, long n) {
  CampaignDesign d;
  d.seed = 42;
  d.cases = n;
  d.sampling = sampling;
  ParameterDistribution spin{"debris_spin_deg_s", DistributionKind::kUniform, 1, 0.0, 23.9, {}, {}, {}};
  ParameterDistribution dir{"debris_spin_direction", DistributionKind::kSphere, 3, 0, 0, {}, {}, {}};
  ParameterDistribution r{"R_wheel", DistributionKind::kUniform, 1, 120.0, 200.0, {}, {}, {}};
  ParameterDistribution fixed{"wheel_momentum_max_Nms", DistributionKind::kFixed, 1, 0, 0, {}, {}, {1.0}};
  d.parameters = {spin, dir, r, fixed};
  return d;
}

void ExpectOnePerStratum(const CaseSampler& sampler, long n) {
  for (int j = 0; j < sampler.Dimensions(); ++j) {
    std::set<long> strata;
    for (long i = 0; i < n; ++i) {
      const double u = sampler.UnitPoint(i)[static_cast<std::size_t>(j)];
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(static_cast<long>(std::floor(u * static_cast<double>(n))));
    }
    EXPECT_EQ(static_cast<long>(strata.size()), n) << "dimension " << j;
  }
}

void ExpectInRanges(const CaseSampler& sampler, long n) {
  for (long i = 0; i < n; ++i) {
    const CaseParameters c = sampler.Case(i);
    const double spin = (*c.Find("debris_spin_deg_s"))[0];
    EXPECT_GE(spin, 0.0);
    EXPECT_LE(spin, 23.9);
    const std::vector<double>& d = *c.Find("debris_spin_direction");
    EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0, kTight);
    const double r = (*c.Find("R_wheel"))[0];
    EXPECT_GE(r, 120.0);
    EXPECT_LE(r, 200.0);
    EXPECT_EQ((*c.Find("wheel_momentum_max_Nms"))[0], 1.0);
  }
}

TEST(Sampling, LatinHypercubeHasOneCasePerStratumInEveryDimension) {
  for (long n : {1L, 7L, 50L}) {
    const CaseSampler sampler(Design(Sampling::kLatinHypercube, n));
    EXPECT_EQ(sampler.Dimensions(), 4);  // spin 1 + sphere 2 + R 1 + fixed 0
    ExpectOnePerStratum(sampler, n);
    ExpectInRanges(sampler, n);
  }
}

TEST(Sampling, SobolPowerOfTwoPointsFillEveryDyadicStratum) {
  for (long n : {8L, 64L}) {
    const CaseSampler sampler(Design(Sampling::kSobol, n));
    ExpectOnePerStratum(sampler, n);
    ExpectInRanges(sampler, n);
  }
  // Point 0 is the origin: every uniform parameter at its minimum.
  const CaseSampler sampler(Design(Sampling::kSobol, 4));
  EXPECT_EQ((*sampler.Case(0).Find("R_wheel"))[0], 120.0);
}

TEST(Sampling, RandomDependsOnSeedAndIndexOnly) {
  const CaseSampler a(Design(Sampling::kRandom, 100));
  const CaseSampler b(Design(Sampling::kRandom, 5));  // another N: same case 3
  EXPECT_EQ(a.UnitPoint(3), b.UnitPoint(3));
  EXPECT_NE(a.UnitPoint(3), a.UnitPoint(4));
  CampaignDesign other = Design(Sampling::kRandom, 100);
  other.seed = 43;
  EXPECT_NE(CaseSampler(other).UnitPoint(3), a.UnitPoint(3));
  ExpectInRanges(a, 100);
  // The mean of 100 × 4 uniforms is within 5 σ (σ = sqrt(1/12/400) ≈ 0.0144) of 1/2.
  double sum = 0.0;
  for (long i = 0; i < 100; ++i) {
    for (double u : a.UnitPoint(i)) sum += u;
  }
  EXPECT_NEAR(sum / 400.0, 0.5, 5 * 0.0144);
}

TEST(Sampling, SweepIsTheFullGridLastAxisFastest) {
  CampaignDesign d;
  d.kind = CampaignKind::kSweep;
  d.grid = {{"inertia_ratio", {0.5, 1.0, 3.0}}, {"R_wheel", {120, 200}}};
  d.cases = 6;
  const CaseSampler s(d);
  EXPECT_EQ((*s.Case(0).Find("inertia_ratio"))[0], 0.5);
  EXPECT_EQ((*s.Case(1).Find("R_wheel"))[0], 200.0);
  EXPECT_EQ((*s.Case(5).Find("inertia_ratio"))[0], 3.0);
  EXPECT_EQ((*s.Case(4).Find("R_wheel"))[0], 120.0);
}

TEST(Statistics, ClopperPearsonMatchesClosedFormsAndTables) {
  // x = 0: upper = 1 − (α/2)^(1/n); x = n: lower = (α/2)^(1/n).
  const ProportionInterval none = ClopperPearson(0, 10);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 1.0 - std::pow(0.025, 0.1), kTight);
  const ProportionInterval all = ClopperPearson(10, 10);
  EXPECT_NEAR(all.lower, std::pow(0.025, 0.1), kTight);
  EXPECT_EQ(all.upper, 1.0);
  // 5 of 10: [0.1871, 0.8129] (standard tables).
  const ProportionInterval half = ClopperPearson(5, 10);
  EXPECT_NEAR(half.lower, 0.1871, kTable);
  EXPECT_NEAR(half.upper, 0.8129, kTable);
}

TEST(Statistics, QuantileAndCorrelation) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_NEAR(Quantile(v, 0.5), 2.5, kTight);
  EXPECT_NEAR(Quantile(v, 1.0), 4.0, kTight);
  EXPECT_NEAR(*Correlation({1, 2, 3}, {2, 4, 6}), 1.0, kTight);
  EXPECT_NEAR(*Correlation({1, 2, 3}, {3, 2, 1}), -1.0, kTight);
  EXPECT_FALSE(Correlation({1, 1, 1}, {1, 2, 3}).has_value());
}

}  // namespace
}  // namespace tumbledock::analysis
