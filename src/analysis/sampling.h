#pragma once
/// The parameter space of a campaign and the values each case takes.
///
/// A case i of a campaign with seed s receives a point u_i ∈ [0, 1)^D (D = the sum of the
/// parameters' dimensions, in the order the parameters are listed) and maps it through each
/// parameter's distribution:
///   uniform [min, max]       1 dimension   x = min + u·(max − min)
///   normal (mean, σ)         1 per value   x = mean + σ·Φ⁻¹(u)   (u kept inside (0, 1))
///   sphere                   2 dimensions  z = 1 − 2u₁, φ = 2π·u₂, x = (√(1−z²)cos φ, √(1−z²)sin φ, z)
///                                          (uniform on the unit sphere: Archimedes' theorem)
///   fixed                    0 dimensions  x = the given value
/// The point u_i comes from one of three samplers:
///   random  Philox4x32-10 (Random123) keyed by the seed, counter (i, dimension): u_i depends on
///           (seed, i) only, never on the thread that runs the case or on the completion order;
///   lhs     Latin hypercube: u_ij = (π_j(i) + v_ij)/N with π_j a permutation of 0..N−1 drawn by
///           Fisher–Yates from Philox keyed by the seed (stream "permutation", dimension j) and
///           v_ij a Philox jitter keyed by (seed, i): exactly one case per stratum [k/N, (k+1)/N)
///           in every dimension. The permutations depend on N and the seed (inherent to LHS);
///   sobol   the i-th point (i = 0, 1, ...) of Boost.Random's unscrambled Sobol sequence in D
///           dimensions (Joe–Kuo directions); the seed is not used. The first 2^m points put one
///           point in every dyadic stratum [k/2^m, (k+1)/2^m) of each dimension; point 0 is the
///           origin (every uniform parameter at its min).
/// A sweep is a full grid over one to three scalar parameters; case i is the multi-index of i
/// with the last axis varying fastest.
///
/// No spacecraft words here: a parameter is a name and a value vector; scenario/ gives them meaning.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/case_parameters.h"

namespace tumbledock::analysis {

enum class DistributionKind { kUniform, kNormal, kSphere, kFixed };
const char* ToString(DistributionKind kind);

/// One varied parameter. `size` is the number of components of its value (1 for a scalar,
/// 3 for a vector or direction). Units are the caller's (the name carries them).
struct ParameterDistribution {
  std::string name;
  DistributionKind kind = DistributionKind::kFixed;
  int size = 1;
  double min = 0.0;             ///< uniform: lower bound
  double max = 0.0;             ///< uniform: upper bound (≥ min)
  std::vector<double> mean;     ///< normal: mean per component (size entries)
  std::vector<double> sigma;    ///< normal: standard deviation per component (≥ 0)
  std::vector<double> value;    ///< fixed: the value (size entries)
  /// How many coordinates of u the parameter consumes.
  int Dimensions() const;
};

enum class Sampling { kRandom, kLatinHypercube, kSobol };
const char* ToString(Sampling sampling);

/// One axis of a sweep grid: a scalar parameter and the values it takes (in order).
struct GridAxis {
  /// Evenly spaced values of an axis given as min and max without a number of points.
  static constexpr long kDefaultPoints = 11;
  std::string name;
  std::vector<double> values;
};

enum class CampaignKind { kMonteCarlo, kSweep };
const char* ToString(CampaignKind kind);

struct CampaignDesign {
  CampaignKind kind = CampaignKind::kMonteCarlo;
  std::uint64_t seed = 1;
  long cases = 0;  ///< montecarlo: N; sweep: the product of the axis sizes
  Sampling sampling = Sampling::kRandom;
  std::vector<ParameterDistribution> parameters;  ///< montecarlo
  std::vector<GridAxis> grid;                     ///< sweep (1 to 3 axes)
};

/// A case's parameter values (scenario/case_parameters.h is their one home).
using scenario::CaseParameters;
using scenario::NamedValue;

/// Philox4x32-10 uniform in [0, 1) with 53 random bits, for (seed, counter words a, b, c).
double PhiloxUniform(std::uint64_t seed, std::uint64_t a, std::uint32_t b, std::uint32_t c);

/// Point `index` of a randomly shifted Sobol sequence in [0, 1)^dimensions (randomised quasi-Monte
/// Carlo, Cranley–Patterson rotation): u_j = frac(s_j + v_ij), v_i the i-th point of Boost's
/// Sobol sequence (point 0 the origin, as the sobol sampler above) and s_j = Philox(seed, 0, j,
/// stream). The shift keeps the sequence's stratification (one point per dyadic stratum for the
/// first 2^m points, modulo the wrap) and makes two streams or seeds give disjoint point sets, so
/// a search seeded differently does not share its sample points. Depends on (seed, stream,
/// index) only.
std::vector<double> ShiftedSobolPoint(std::uint64_t seed, std::uint32_t stream, long index,
                                      int dimensions);

/// The parameter values at a point u ∈ [0, 1)^D (D = the parameters' dimensions, in order),
/// through each distribution as above; index 0. The one mapping every sampler and the
/// probabilistic kinds (analysis/reliability.h, analysis/sensitivity.h) share.
CaseParameters ParametersAtUnitPoint(const std::vector<ParameterDistribution>& parameters,
                                     const std::vector<double>& u);
/// A name per coordinate of u: the parameter's name for a scalar, name[x|y|z] for a normal vector,
/// name[polar] (u₁: z = 1 − 2u₁) and name[azimuth] (u₂: φ = 2πu₂) for a sphere direction.
std::vector<std::string> UnitCoordinateNames(const std::vector<ParameterDistribution>& parameters);

/// Maps the case index to its parameter values. Immutable after construction, so any number
/// of threads may call Case() at once.
class CaseSampler {
 public:
  explicit CaseSampler(CampaignDesign design);
  const CampaignDesign& design() const { return design_; }
  int Dimensions() const { return dimensions_; }
  /// The point u_i ∈ [0, 1)^D of case i (montecarlo only).
  std::vector<double> UnitPoint(long index) const;
  CaseParameters Case(long index) const;

 private:
  CampaignDesign design_;
  int dimensions_ = 0;
  std::vector<std::vector<long>> permutations_;  ///< LHS: π_j per dimension
};

}  // namespace tumbledock::analysis
