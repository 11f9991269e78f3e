#pragma once
/// Variance-based sensitivity: Sobol' first-order and total indices of each output of a model of
/// the campaign's uncertain inputs (analysis/unit_model.h), with OpenTURNS' pick-freeze design
/// (SobolIndicesExperiment: N(D + 2) points from two independent samples A, B of size N and the D
/// matrices A with column j taken from B) and one of its estimators — Saltelli (2010), Jansen
/// (1999), Martinez (2011), Mauntz–Kucherenko (2007) — with bootstrap intervals.
///
///   S_j  = V[E(y | u_j)] / V[y]      the share of the variance u_j explains alone
///   S_Tj = E[V(y | u_~j)] / V[y]     the share it takes part in, interactions included
///
/// Inputs are the unit cube's coordinates (UnitCoordinateNames): a sphere direction has two,
/// name[polar] and name[azimuth], which are independent and uniform, so the indices are defined;
/// the direction's own total index is at most the sum of its two. The inputs must be independent
/// (the campaign's distributions are).
///
/// Determinism: OpenTURNS' generator (the design, the bootstrap) is seeded from `seed`; the
/// evaluations run on the engine (analysis/unit_model_ot.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/unit_model.h"

namespace tumbledock::analysis {

enum class SobolEstimator { kSaltelli, kJansen, kMartinez, kMauntzKucherenko };
const char* ToString(SobolEstimator estimator);
/// The names studies use: saltelli, jansen, martinez, mauntz_kucherenko.
std::vector<std::string> SobolEstimatorNames();

struct SensitivitySettings {
  long base_samples = 256;  ///< N; the design has N(D + 2) points
  /// Martinez by default: its indices are correlation coefficients, so they stay in [−1, 1] at the
  /// small N a feasibility study affords (Saltelli's first-order index came out at 1.17 for a
  /// total of 0.79 at N = 64 on the CubeSat study); all four agree on Ishigami at N = 20000.
  SobolEstimator estimator = SobolEstimator::kMartinez;
  long bootstrap = 200;     ///< bootstrap resamples of the intervals
  double confidence = 0.95; ///< the intervals' level
};

struct SobolIndex {
  double value = 0.0;
  double lower = 0.0;  ///< bootstrap interval at the settings' confidence
  double upper = 0.0;
};

struct OutputSensitivity {
  std::string output;
  double mean = 0.0;
  double variance = 0.0;  ///< of the A and B samples (2N points)
  /// False when the output does not vary (every run the same value): the indices are undefined,
  /// left empty.
  bool defined = true;
  /// Evaluations without a value (NaN: a run that failed numerically), given the largest finite
  /// value of the output (a failure as the worst outcome seen) so the pick-freeze design stays
  /// whole; reported so a reader can judge the indices.
  long non_finite = 0;
  std::vector<SobolIndex> first;  ///< per input, in the model's order
  std::vector<SobolIndex> total;
};

struct SensitivityResult {
  std::vector<std::string> inputs;
  std::vector<OutputSensitivity> outputs;
  SensitivitySettings settings;
  long simulations = 0;  ///< N(D + 2)
  double wall_time = 0.0;  ///< [s]
};

SensitivityResult EstimateSobolIndices(const UnitModel& model, const SensitivitySettings& settings,
                                       std::uint64_t seed, const ModelRunOptions& options);

}  // namespace tumbledock::analysis
