#include "study/probabilistic_spec.h"

#include <cmath>

#include "core/input_limits.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

scenario::RunQuantity ReadQuantity(StudyReader& r, const std::string& at,
                                   scenario::RunQuantity fallback) {
  const std::string name = r.Choice(at, scenario::ToString(fallback), scenario::RunQuantityNames());
  return scenario::RunQuantityNamed(name).value_or(fallback);
}

/// Subset simulation holds every level's samples (inputs and outputs) in OpenTURNS at once.
void CheckReliabilitySize(StudyReader& r, const analysis::ReliabilitySettings& a) {
  const double samples = static_cast<double>(a.samples_per_level) * a.max_levels;
  if (samples > static_cast<double>(kMaxProbabilisticSamples)) {
    r.AddIssue("/reliability/samples_per_level",
               std::to_string(a.samples_per_level) + " samples per level × " +
                   std::to_string(a.max_levels) + " levels (/reliability/max_levels) are " +
                   ShowCount(samples) + " simulations, more than the limit of " +
                   ShowCount(static_cast<double>(kMaxProbabilisticSamples)) +
                   " of a probabilistic study");
  }
}

/// The Sobol' design has N·(D + 2) points, all held at once, and each bootstrap resample
/// recomputes the indices over all of them.
void CheckSensitivitySize(StudyReader& r, const analysis::SensitivitySettings& a, int dimensions) {
  const double points = static_cast<double>(a.base_samples) * (dimensions + 2);
  if (points > static_cast<double>(kMaxProbabilisticSamples)) {
    r.AddIssue("/sensitivity/base_samples",
               "N = " + std::to_string(a.base_samples) + " over D = " + std::to_string(dimensions) +
                   " uncertain dimensions is a design of N·(D + 2) = " + ShowCount(points) +
                   " simulations, more than the limit of " +
                   ShowCount(static_cast<double>(kMaxProbabilisticSamples)) +
                   " of a probabilistic study");
    return;
  }
  const double work = points * static_cast<double>(a.bootstrap);
  if (work > kMaxBootstrapWork) {
    r.AddIssue("/sensitivity/bootstrap",
               std::to_string(a.bootstrap) + " bootstrap resamples of a design of " +
                   ShowCount(points) + " points are " + ShowCount(work) +
                   " point visits, more than the limit of " + ShowCount(kMaxBootstrapWork) +
                   "; lower bootstrap or base_samples");
  }
}

}  // namespace

ReliabilitySpec ReadReliabilitySpec(StudyReader& r, const scenario::SimulationSpec& simulation) {
  ReliabilitySpec s;
  analysis::ReliabilitySettings& a = s.settings;
  s.quantity = ReadQuantity(r, "/reliability/quantity", s.quantity);
  const std::optional<double> capacity = scenario::CapacityOf(simulation, s.quantity);
  if (r.Has("/reliability/threshold")) {
    s.threshold = r.RequiredNumber("/reliability/threshold", Bounds::Positive());
  } else if (capacity) {
    s.threshold = r.Number("/reliability/threshold", *capacity);
  } else {
    r.AddIssue("/reliability/threshold",
               std::string("missing: the study gives no capacity for ") +
                   scenario::ToString(s.quantity) + " to compare with; give the threshold");
  }
  if (s.quantity == scenario::RunQuantity::kCaptureTime &&
      s.threshold >= simulation.settings.duration) {
    r.AddIssue("/reliability/threshold",
               "a capture-time threshold must be below the run's duration (" +
                   std::to_string(simulation.settings.duration) +
                   " s): a run that does not capture counts as taking the duration");
  }
  a.samples_per_level = r.Integer("/reliability/samples_per_level", a.samples_per_level,
                                  Bounds{100.0, std::nullopt, 1.0e6});
  a.conditional_probability = r.Number("/reliability/conditional_probability",
                                        a.conditional_probability, Bounds::Closed(0.01, 0.5));
  const double chains = static_cast<double>(a.samples_per_level) * a.conditional_probability;
  if (std::abs(chains - std::round(chains)) > 1e-9 || std::round(chains) < 1.0 ||
      a.samples_per_level % static_cast<long>(std::round(chains)) != 0) {
    r.AddIssue("/reliability/samples_per_level",
               "samples_per_level × conditional_probability (" + std::to_string(chains) +
                   ") must be a whole number of Markov chains that divides samples_per_level "
                   "(e.g. 1000 × 0.1 = 100 chains of 10 steps)");
  }
  a.proposal_range = r.Number("/reliability/proposal_range", a.proposal_range, Bounds::Positive());
  a.max_levels = r.SmallInteger("/reliability/max_levels", 8, Bounds{1.0, std::nullopt, 30.0});
  a.crude_comparison = r.Boolean("/reliability/crude_comparison", a.crude_comparison);
  CheckReliabilitySize(r, a);
  a.failure_points = r.SmallInteger("/reliability/failure_points", a.failure_points,
                                    Bounds{1.0, std::nullopt, 100.0});
  return s;
}

SensitivitySpec ReadSensitivitySpec(StudyReader& r, int dimensions) {
  SensitivitySpec s;
  analysis::SensitivitySettings& a = s.settings;
  if (r.Has("/sensitivity/outputs")) {
    s.outputs.clear();
    const json& outputs = r.document().at(json::json_pointer("/sensitivity/outputs"));
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      s.outputs.push_back(ReadQuantity(r, "/sensitivity/outputs/" + std::to_string(k),
                                       scenario::RunQuantity::kPeakWheelMomentum));
    }
    for (std::size_t k = 0; k < s.outputs.size(); ++k) {
      for (std::size_t j = 0; j < k; ++j) {
        if (s.outputs[j] == s.outputs[k]) {
          r.AddIssue("/sensitivity/outputs/" + std::to_string(k),
                     std::string("repeats ") + scenario::ToString(s.outputs[k]));
        }
      }
    }
    if (s.outputs.empty()) r.AddIssue("/sensitivity/outputs", "give at least one output");
  } else {
    json names = json::array();
    for (scenario::RunQuantity q : s.outputs) names.push_back(scenario::ToString(q));
    r.resolved()[json::json_pointer("/sensitivity/outputs")] = names;
  }
  a.base_samples = r.Integer("/sensitivity/base_samples", 128, Bounds{8.0, std::nullopt, 1.0e6});
  const std::string estimator = r.Choice("/sensitivity/estimator", analysis::ToString(a.estimator),
                                         analysis::SobolEstimatorNames());
  for (analysis::SobolEstimator e :
       {analysis::SobolEstimator::kSaltelli, analysis::SobolEstimator::kJansen,
        analysis::SobolEstimator::kMartinez, analysis::SobolEstimator::kMauntzKucherenko}) {
    if (estimator == analysis::ToString(e)) a.estimator = e;
  }
  a.bootstrap = r.Integer("/sensitivity/bootstrap", a.bootstrap, Bounds{1.0, std::nullopt, 1.0e5});
  a.confidence = r.Number("/sensitivity/confidence", a.confidence, Bounds{std::nullopt, 0.0, 0.999});
  CheckSensitivitySize(r, a, dimensions);
  return s;
}

}  // namespace tumbledock::study
