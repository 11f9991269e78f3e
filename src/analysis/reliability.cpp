#include "analysis/reliability.h"

#include <openturns/CompositeRandomVector.hxx>
#include <openturns/Greater.hxx>
#include <openturns/MonteCarloExperiment.hxx>
#include <openturns/ProbabilitySimulationAlgorithm.hxx>
#include <openturns/RandomVector.hxx>
#include <openturns/SubsetSampling.hxx>
#include <openturns/ThresholdEvent.hxx>

#include <algorithm>
#include <atomic>
#include <memory>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "analysis/unit_model_ot.h"

namespace tumbledock::analysis {
namespace {

constexpr std::uint64_t kCrudeStream = 0x9E3779B97F4A7C15ULL;

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("reliability settings: " + what);
}

/// N·p₀ (the chains of a level, at least one), dividing N.
long ChainsPerLevel(const ReliabilitySettings& s) {
  return std::max<long>(1, std::lround(static_cast<double>(s.samples_per_level) * s.conditional_probability));
}

/// The model with a non-finite value replaced by kFailureValue and counted (concurrently).
UnitModel FailuresExceed(const UnitModel& model, std::shared_ptr<std::atomic<long>> count) {
  UnitModel m = model;
  m.evaluate = [f = model.evaluate, count](const std::vector<double>& u) {
    std::vector<double> y = f(u);
    if (!std::isfinite(y[0])) {
      y[0] = kFailureValue;
      count->fetch_add(1);
    }
    return y;
  };
  return m;
}

OT::ThresholdEvent ExceedanceEvent(const OT::Function& f, int dimensions, double threshold) {
  const OT::RandomVector x(InputDistribution(InputSpace::kStandardNormal, dimensions));
  return OT::ThresholdEvent(OT::CompositeRandomVector(f, x), OT::Greater(), threshold);
}

std::vector<FailurePoint> MostLikely(const OT::Sample& z, const OT::Sample& y, int count) {
  std::vector<FailurePoint> points;
  for (OT::UnsignedInteger i = 0; i < z.getSize(); ++i) {
    FailurePoint p;
    double r2 = 0.0;
    for (OT::UnsignedInteger j = 0; j < z.getDimension(); ++j) {
      p.u.push_back(UnitFromStandardNormal(z(i, j)));
      r2 += z(i, j) * z(i, j);
    }
    p.distance = std::sqrt(r2);
    p.value = y(i, 0);
    points.push_back(std::move(p));
  }
  // Stable: equal distances keep the sample's order (deterministic).
  std::stable_sort(points.begin(), points.end(),
                   [](const FailurePoint& a, const FailurePoint& b) { return a.distance < b.distance; });
  // A chain that rejects its proposal stays put: the same point appears several times; keep one.
  std::vector<FailurePoint> distinct;
  for (FailurePoint& p : points) {
    if (distinct.size() == static_cast<std::size_t>(count)) break;
    if (!distinct.empty() && distinct.back().u == p.u) continue;
    distinct.push_back(std::move(p));
  }
  return distinct;
}

}  // namespace

CrudeEstimate EstimateExceedanceByCrudeSampling(const UnitModel& model, double threshold,
                                                long samples, long block, std::uint64_t seed,
                                                ModelRunOptions options, ModelCounter* counter) {
  if (samples < 1 || block < 1) throw std::invalid_argument("crude sampling: at least one sample");
  options.stage = "crude Monte Carlo";
  options.planned = samples;
  ModelCounter local;
  if (counter == nullptr) counter = &local;
  const auto failures = std::make_shared<std::atomic<long>>(0);
  const OT::Function f = ToOpenTurnsFunction(FailuresExceed(model, failures),
                                             InputSpace::kStandardNormal, &options, counter);
  OT::ProbabilitySimulationAlgorithm crude(
      ExceedanceEvent(f, static_cast<int>(model.inputs.size()), threshold),
      OT::MonteCarloExperiment());
  crude.setBlockSize(static_cast<OT::UnsignedInteger>(block));
  crude.setMaximumOuterSampling(static_cast<OT::UnsignedInteger>((samples + block - 1) / block));
  crude.setMaximumCoefficientOfVariation(-1.0);  // never stop early: the same cost is the point
  crude.setMaximumStandardDeviation(-1.0);
  SeedOpenTurns(seed);
  crude.run();
  const OT::ProbabilitySimulationResult r = crude.getResult();
  CrudeEstimate c;
  c.non_finite = failures->load();
  c.samples = static_cast<long>(r.getOuterSampling() * r.getBlockSize());
  c.failures = std::lround(r.getProbabilityEstimate() * static_cast<double>(c.samples));
  c.interval = ClopperPearson(c.failures, c.samples);
  if (c.failures > 0) {
    const double p = c.interval.estimate;
    c.coefficient_of_variation = std::sqrt((1.0 - p) / (static_cast<double>(c.samples) * p));
  }
  return c;
}

ReliabilityResult EstimateExceedanceProbability(const UnitModel& model, double threshold,
                                                const ReliabilitySettings& s, std::uint64_t seed,
                                                const ModelRunOptions& options) {
  Check(model.outputs.size() == 1, "the model has one output, the quantity compared");
  Check(s.samples_per_level >= 10, "at least 10 samples per level");
  Check(s.conditional_probability > 0.0 && s.conditional_probability < 0.5,
        "the conditional probability p0 in (0, 0.5)");
  Check(s.proposal_range > 0.0, "a positive proposal range");
  Check(s.max_levels >= 1, "at least one level");
  Check(std::isfinite(threshold), "a finite threshold");
  Check(s.samples_per_level % ChainsPerLevel(s) == 0,
        "samples per level N a multiple of N·p0 (the chains of a level): each chain takes N/(N·p0) "
        "steps");
  const auto start = std::chrono::steady_clock::now();
  const int dimensions = static_cast<int>(model.inputs.size());

  ModelRunOptions ss_options = options;
  ss_options.stage = "subset simulation";
  ModelCounter counter;
  const auto failures = std::make_shared<std::atomic<long>>(0);
  const OT::Function f = ToOpenTurnsFunction(FailuresExceed(model, failures),
                                             InputSpace::kStandardNormal, &ss_options, &counter);
  OT::SubsetSampling ss(ExceedanceEvent(f, dimensions, threshold), s.proposal_range,
                        s.conditional_probability);
  // N = outer × block. OpenTURNS 1.20 advances each Markov chain once per outer step, so one
  // outer step of N (block = N) leaves the chains at their seeds: measured, 40 repetitions at
  // β = 3.5, N = 500 gave an empirical CV of 1.15 against 0.44 with 10 steps (the reported CV
  // 0.40 either way). So: a block of N·p₀ (the number of chains, one engine batch each) and
  // 1/p₀ outer steps.
  const long chains = ChainsPerLevel(s);
  ss.setMaximumOuterSampling(static_cast<OT::UnsignedInteger>(s.samples_per_level / chains));
  ss.setBlockSize(static_cast<OT::UnsignedInteger>(chains));
  ss.setMinimumProbability(std::pow(s.conditional_probability, s.max_levels));
  ss.setKeepEventSample(true);
  SeedOpenTurns(seed);
  ss.run();

  ReliabilityResult r;
  r.threshold = threshold;
  const OT::ProbabilitySimulationResult& result = ss.getResult();
  r.probability = result.getProbabilityEstimate();
  r.coefficient_of_variation = result.getCoefficientOfVariation();
  r.simulations = counter.evaluations;
  r.non_finite = failures->load();
  const OT::Point t = ss.getThresholdPerStep();
  const OT::Point p = ss.getProbabilityEstimatePerStep();
  const OT::Point cv = ss.getCoefficientOfVariationPerStep();
  for (OT::UnsignedInteger k = 0; k < t.getDimension(); ++k) {
    // OpenTURNS gives the cumulative estimate per step; the level's conditional one is the ratio.
    const double cumulative = p[k];
    const double before = k == 0 ? 1.0 : p[k - 1];
    r.levels.push_back({t[k], before > 0.0 ? cumulative / before : 0.0, cv[k]});
  }
  r.reached_threshold = !r.levels.empty() && r.levels.back().threshold >= threshold;
  r.most_likely_failures =
      MostLikely(ss.getEventInputSample(), ss.getEventOutputSample(), s.failure_points);

  if (s.crude_comparison) {
    ModelCounter crude_counter;
    // Another stream of the study seed: the comparison shares no draws with the subset levels.
    r.crude = EstimateExceedanceByCrudeSampling(model, threshold, r.simulations,
                                                s.samples_per_level, seed ^ kCrudeStream, options,
                                                &crude_counter);
    r.crude_simulations = crude_counter.evaluations;
    r.non_finite += r.crude->non_finite;
  }
  if (r.probability > 0.0 && r.coefficient_of_variation > 0.0) {
    const double n = static_cast<double>(r.crude ? r.crude->samples : r.simulations);
    r.crude_cv_at_estimate = std::sqrt((1.0 - r.probability) / (n * r.probability));
    r.variance_reduction = std::pow(*r.crude_cv_at_estimate / r.coefficient_of_variation, 2);
  }
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace tumbledock::analysis
