#include "analysis/sensitivity.h"

#include <openturns/Interval.hxx>
#include <openturns/JansenSensitivityAlgorithm.hxx>
#include <openturns/MartinezSensitivityAlgorithm.hxx>
#include <openturns/MauntzKucherenkoSensitivityAlgorithm.hxx>
#include <openturns/SaltelliSensitivityAlgorithm.hxx>
#include <openturns/SobolIndicesExperiment.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "analysis/unit_model_ot.h"

namespace tumbledock::analysis {
namespace {

std::unique_ptr<OT::SobolIndicesAlgorithmImplementation> Algorithm(SobolEstimator e,
                                                                   const OT::Sample& x,
                                                                   const OT::Sample& y,
                                                                   OT::UnsignedInteger n) {
  switch (e) {
    case SobolEstimator::kSaltelli: return std::make_unique<OT::SaltelliSensitivityAlgorithm>(x, y, n);
    case SobolEstimator::kJansen: return std::make_unique<OT::JansenSensitivityAlgorithm>(x, y, n);
    case SobolEstimator::kMartinez: return std::make_unique<OT::MartinezSensitivityAlgorithm>(x, y, n);
    case SobolEstimator::kMauntzKucherenko:
      return std::make_unique<OT::MauntzKucherenkoSensitivityAlgorithm>(x, y, n);
  }
  throw std::logic_error("unknown Sobol estimator");
}

std::vector<SobolIndex> Indices(const OT::Point& value, const OT::Interval& interval) {
  std::vector<SobolIndex> out;
  const OT::Point lo = interval.getLowerBound();
  const OT::Point hi = interval.getUpperBound();
  for (OT::UnsignedInteger j = 0; j < value.getDimension(); ++j) out.push_back({value[j], lo[j], hi[j]});
  return out;
}

}  // namespace

const char* ToString(SobolEstimator e) {
  switch (e) {
    case SobolEstimator::kSaltelli: return "saltelli";
    case SobolEstimator::kJansen: return "jansen";
    case SobolEstimator::kMartinez: return "martinez";
    case SobolEstimator::kMauntzKucherenko: return "mauntz_kucherenko";
  }
  return "?";
}

std::vector<std::string> SobolEstimatorNames() {
  return {"saltelli", "jansen", "martinez", "mauntz_kucherenko"};
}

SensitivityResult EstimateSobolIndices(const UnitModel& model, const SensitivitySettings& s,
                                       std::uint64_t seed, const ModelRunOptions& options) {
  if (s.base_samples < 2) throw std::invalid_argument("sensitivity: at least 2 base samples");
  if (s.bootstrap < 1) throw std::invalid_argument("sensitivity: at least 1 bootstrap resample");
  if (!(s.confidence > 0.0 && s.confidence < 1.0)) {
    throw std::invalid_argument("sensitivity: a confidence level in (0, 1)");
  }
  const auto start = std::chrono::steady_clock::now();
  const OT::UnsignedInteger d = model.inputs.size();
  const OT::UnsignedInteger n = static_cast<OT::UnsignedInteger>(s.base_samples);

  SeedOpenTurns(seed);
  const OT::SobolIndicesExperiment experiment(
      InputDistribution(InputSpace::kUniform, static_cast<int>(d)), n, false);
  const OT::Sample x = experiment.generate();

  ModelRunOptions run = options;
  run.stage = run.stage.empty() ? "Sobol design" : run.stage;
  run.planned = static_cast<long>(x.getSize());
  ModelCounter counter;
  const OT::Function f = ToOpenTurnsFunction(model, InputSpace::kUniform, &run, &counter);
  OT::Sample y = f(x);
  std::vector<long> non_finite(y.getDimension(), 0);
  for (OT::UnsignedInteger k = 0; k < y.getDimension(); ++k) {
    double largest = -std::numeric_limits<double>::infinity();
    for (OT::UnsignedInteger i = 0; i < y.getSize(); ++i) {
      if (std::isfinite(y(i, k))) largest = std::max(largest, y(i, k));
    }
    for (OT::UnsignedInteger i = 0; i < y.getSize(); ++i) {
      if (!std::isfinite(y(i, k))) {
        y(i, k) = std::isfinite(largest) ? largest : 0.0;
        ++non_finite[k];
      }
    }
  }

  SensitivityResult r;
  r.inputs = model.inputs;
  r.settings = s;
  r.simulations = counter.evaluations;
  for (OT::UnsignedInteger k = 0; k < y.getDimension(); ++k) {
    OutputSensitivity o;
    o.output = model.outputs[k];
    o.non_finite = non_finite[k];
    // The mean and variance of the 2N independent points (A and B), as the estimators use them.
    const OT::Sample ab = y.getMarginal(k).select([&] {
      OT::Indices first(2 * n);
      first.fill();
      return first;
    }());
    o.mean = ab.computeMean()[0];
    o.variance = ab.computeVariance()[0];
    // Constant (every run the same value, e.g. a capture time censored at the duration): the
    // variance is rounding noise, the indices undefined. Judged on the whole design, which is what
    // OpenTURNS divides by.
    const double range = y.getMarginal(k).getMax()[0] - y.getMarginal(k).getMin()[0];
    o.defined = range > 1e-12 * std::max(1.0, std::abs(o.mean));
    if (o.defined) {
      auto algorithm = Algorithm(s.estimator, x, y.getMarginal(k), n);
      algorithm->setBootstrapSize(static_cast<OT::UnsignedInteger>(s.bootstrap));
      algorithm->setConfidenceLevel(s.confidence);
      // The bootstrap draws from OpenTURNS' generator: seeded per output, so an output's
      // intervals do not depend on which outputs come before it.
      SeedOpenTurns(seed + 1 + k);
      o.first = Indices(algorithm->getFirstOrderIndices(), algorithm->getFirstOrderIndicesInterval());
      o.total = Indices(algorithm->getTotalOrderIndices(), algorithm->getTotalOrderIndicesInterval());
    }
    r.outputs.push_back(std::move(o));
  }
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace tumbledock::analysis
