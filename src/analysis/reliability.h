#pragma once
/// Rare-event probabilities, P_f = P(y(X) > t), for a model of the campaign's uncertain inputs
/// (analysis/unit_model.h), by subset simulation (Au & Beck 2001) with OpenTURNS' SubsetSampling
/// in the standard normal space, beside a crude Monte Carlo of the same cost (OpenTURNS'
/// ProbabilitySimulationAlgorithm with a MonteCarloExperiment) so the variance reduction is
/// measured, not claimed.
///
/// Subset simulation writes P_f = Π_k P(y > t_k | y > t_{k−1}): each level draws N samples
/// (the first by direct sampling, the next by Metropolis–Hastings chains started from the previous
/// level's samples above its threshold), t_k is the (1 − p₀) quantile of the level's values until
/// it passes t. Its coefficient of variation is OpenTURNS' (the levels' CVs with the chains'
/// correlation, Au & Beck eq. 29), an estimate itself: the committed checks compare it with the
/// spread over repetitions (tests/analysis/reliability_test.cpp). Cost ≈ N·(1 + (1 − p₀)·(L − 1))
/// evaluations for L levels, against ≈ (1 − P_f)/(P_f·CV²) for crude sampling at the same CV.
///
/// Most likely failure points: the final level's distinct samples in the failure domain nearest the
/// origin of the standard normal space (the largest joint density; the nearest approximates the
/// FORM design point), with their distance β = |z|.
///
/// A model value that is not finite (a run that failed numerically) counts as exceeding any
/// threshold: it is given the value kFailureValue and counted (non_finite).
///
/// Determinism: OpenTURNS' generator is seeded from `seed` and used on the calling thread only;
/// every batch runs on the engine (analysis/unit_model_ot.cpp), so the numbers are the same for
/// any thread count.
#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/statistics.h"
#include "analysis/unit_model.h"

namespace tumbledock::analysis {

/// The value a non-finite model value takes: above any threshold, finite for OpenTURNS' quantiles.
inline constexpr double kFailureValue = 1e300;

struct ReliabilitySettings {
  long samples_per_level = 1000;         ///< N, each level's sample size
  double conditional_probability = 0.1;  ///< p₀, the target conditional probability of a level
  double proposal_range = 2.0;           ///< width of the chains' uniform proposal [σ]
  int max_levels = 10;                   ///< levels at most: the smallest resolvable P_f is p₀^L
  bool crude_comparison = true;          ///< also run crude Monte Carlo of the same cost
  int failure_points = 5;                ///< most likely failure points reported
};

struct SubsetLevel {
  double threshold = 0.0;               ///< t_k (the last one is t itself when reached)
  double conditional_probability = 0.0; ///< P(y > t_k | y > t_{k−1})
  double coefficient_of_variation = 0.0;
};

struct FailurePoint {
  std::vector<double> u;  ///< the unit point (ParametersAtUnitPoint gives its values)
  double value = 0.0;     ///< y at it
  double distance = 0.0;  ///< β = |z| in the standard normal space
};

struct CrudeEstimate {
  long samples = 0;
  long failures = 0;
  ProportionInterval interval;  ///< estimate and Clopper–Pearson 95 % interval
  /// √((1 − p̂)/(n·p̂)); none when no sample failed (the estimate is 0, its CV undefined).
  std::optional<double> coefficient_of_variation;
  long non_finite = 0;  ///< evaluations without a value, counted as failures
};

struct ReliabilityResult {
  double threshold = 0.0;
  double probability = 0.0;               ///< subset simulation's P̂_f
  double coefficient_of_variation = 0.0;  ///< of P̂_f (OpenTURNS)
  long simulations = 0;                   ///< evaluations of subset simulation
  std::vector<SubsetLevel> levels;
  /// False when the levels stopped at p₀^max_levels before reaching t: P̂_f is then the
  /// probability of exceeding the last level's threshold, an upper bound of P_f.
  bool reached_threshold = true;
  std::vector<FailurePoint> most_likely_failures;  ///< nearest first
  std::optional<CrudeEstimate> crude;     ///< crude Monte Carlo of ≈ the same cost
  /// The CV crude sampling of the same cost has at P̂_f, √((1 − P̂_f)/(n·P̂_f)), and the variance
  /// reduction (CV_crude / CV_subset)²: how many times more crude samples the same accuracy needs.
  std::optional<double> crude_cv_at_estimate;
  std::optional<double> variance_reduction;
  long crude_simulations = 0;
  /// Evaluations without a value (NaN: a run that failed numerically), counted as exceeding the
  /// threshold (a failure mode is a failure): subset's and crude's together.
  long non_finite = 0;
  double wall_time = 0.0;  ///< [s]
};

/// P(model output 0 > threshold) over the unit cube's uniform measure (the campaign's
/// distributions). Throws std::invalid_argument on settings out of range.
ReliabilityResult EstimateExceedanceProbability(const UnitModel& model, double threshold,
                                                const ReliabilitySettings& settings,
                                                std::uint64_t seed,
                                                const ModelRunOptions& options);

/// Crude Monte Carlo: `samples` (rounded up to whole blocks of `block`, one engine batch each)
/// independent points; the count above the threshold with its Clopper–Pearson interval.
/// `counter` (may be null) receives the evaluations.
CrudeEstimate EstimateExceedanceByCrudeSampling(const UnitModel& model, double threshold,
                                                long samples, long block, std::uint64_t seed,
                                                ModelRunOptions options, ModelCounter* counter);

}  // namespace tumbledock::analysis
