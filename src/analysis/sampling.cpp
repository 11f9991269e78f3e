#include "analysis/sampling.h"

#include <Random123/philox.h>

#include <boost/math/distributions/normal.hpp>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/constants.h"
#include "core/error.h"

namespace tumbledock::analysis {
namespace {

/// 2⁻⁵³: the spacing of the 53-bit uniforms; a normal's u is kept this far inside (0, 1)
/// because Φ⁻¹(0) = −∞ (Sobol point 0 and LHS can hit u = 0 exactly).
constexpr double kUnitSpacing = 1.0 / 9007199254740992.0;
/// Counter word c that separates the LHS permutation stream from the per-case stream.
constexpr std::uint32_t kCaseStream = 0;
constexpr std::uint32_t kPermutationStream = 1;

double NormalQuantile(double u) {
  static const boost::math::normal_distribution<double> standard(0.0, 1.0);
  const double clamped = std::min(std::max(u, kUnitSpacing), 1.0 - kUnitSpacing);
  return boost::math::quantile(standard, clamped);
}

}  // namespace

const char* ToString(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::kUniform: return "uniform";
    case DistributionKind::kNormal: return "normal";
    case DistributionKind::kSphere: return "sphere";
    case DistributionKind::kFixed: return "fixed";
  }
  return "unknown";
}

const char* ToString(Sampling sampling) {
  switch (sampling) {
    case Sampling::kRandom: return "random";
    case Sampling::kLatinHypercube: return "lhs";
    case Sampling::kSobol: return "sobol";
  }
  return "unknown";
}

const char* ToString(CampaignKind kind) {
  switch (kind) {
    case CampaignKind::kMonteCarlo: return "montecarlo";
    case CampaignKind::kSweep: return "sweep";
  }
  return "unknown";
}

int ParameterDistribution::Dimensions() const {
  switch (kind) {
    case DistributionKind::kUniform: return 1;
    case DistributionKind::kNormal: return size;
    case DistributionKind::kSphere: return 2;
    case DistributionKind::kFixed: return 0;
  }
  return 0;
}

double PhiloxUniform(std::uint64_t seed, std::uint64_t a, std::uint32_t b, std::uint32_t c) {
  using Philox = r123::Philox4x32;
  const Philox::key_type key = {{static_cast<std::uint32_t>(seed),
                                 static_cast<std::uint32_t>(seed >> 32)}};
  const Philox::ctr_type counter = {{static_cast<std::uint32_t>(a),
                                     static_cast<std::uint32_t>(a >> 32), b, c}};
  const Philox::ctr_type r = Philox()(counter, key);
  // 27 + 26 = 53 bits: exactly representable, uniform on the grid k·2⁻⁵³ of [0, 1).
  const double hi = static_cast<double>(r[0] >> 5);
  const double lo = static_cast<double>(r[1] >> 6);
  return (hi * 67108864.0 + lo) * kUnitSpacing;
}

CaseSampler::CaseSampler(CampaignDesign design) : design_(std::move(design)) {
  for (const ParameterDistribution& p : design_.parameters) dimensions_ += p.Dimensions();
  if (design_.kind == CampaignKind::kSweep) {
    long cases = 1;
    for (const GridAxis& axis : design_.grid) cases *= static_cast<long>(axis.values.size());
    TUMBLEDOCK_CHECK(cases == design_.cases, "sweep of " + std::to_string(design_.cases) +
                                                 " cases but a grid of " + std::to_string(cases));
    return;
  }
  TUMBLEDOCK_CHECK(design_.cases > 0, "campaign with " + std::to_string(design_.cases) + " cases");
  if (design_.sampling == Sampling::kLatinHypercube) {
    const long n = design_.cases;
    permutations_.resize(static_cast<std::size_t>(dimensions_));
    for (int j = 0; j < dimensions_; ++j) {
      std::vector<long>& pi = permutations_[static_cast<std::size_t>(j)];
      pi.resize(static_cast<std::size_t>(n));
      for (long k = 0; k < n; ++k) pi[static_cast<std::size_t>(k)] = k;
      // Fisher–Yates: swap position k with a uniform position in [0, k].
      for (long k = n - 1; k > 0; --k) {
        const double u = PhiloxUniform(design_.seed, static_cast<std::uint64_t>(k),
                                       static_cast<std::uint32_t>(j), kPermutationStream);
        const long m = std::min(k, static_cast<long>(u * static_cast<double>(k + 1)));
        std::swap(pi[static_cast<std::size_t>(k)], pi[static_cast<std::size_t>(m)]);
      }
    }
  }
}

std::vector<double> CaseSampler::UnitPoint(long index) const {
  std::vector<double> u(static_cast<std::size_t>(dimensions_));
  switch (design_.sampling) {
    case Sampling::kRandom:
      for (int j = 0; j < dimensions_; ++j) {
        u[static_cast<std::size_t>(j)] =
            PhiloxUniform(design_.seed, static_cast<std::uint64_t>(index),
                          static_cast<std::uint32_t>(j), kCaseStream);
      }
      break;
    case Sampling::kLatinHypercube: {
      const double n = static_cast<double>(design_.cases);
      for (int j = 0; j < dimensions_; ++j) {
        const double jitter = PhiloxUniform(design_.seed, static_cast<std::uint64_t>(index),
                                            static_cast<std::uint32_t>(j), kCaseStream);
        const double stratum = static_cast<double>(
            permutations_[static_cast<std::size_t>(j)][static_cast<std::size_t>(index)]);
        // min() keeps rounding from pushing the top stratum's point onto 1.
        u[static_cast<std::size_t>(j)] = std::min((stratum + jitter) / n, 1.0 - kUnitSpacing);
      }
      break;
    }
    case Sampling::kSobol: {
      // Boost's engine skips the origin (seed(k) yields point k + 1 of the sequence), so case 0
      // is the origin and case i ≥ 1 is seed(i − 1): cases 0..2^m − 1 are the standard net.
      if (dimensions_ == 0 || index == 0) break;
      boost::random::sobol engine(static_cast<std::size_t>(dimensions_));
      engine.seed(static_cast<boost::uint_least64_t>(index - 1));
      for (int j = 0; j < dimensions_; ++j) {
        // 64-bit Sobol integers → the top 53 bits as a double in [0, 1).
        u[static_cast<std::size_t>(j)] = static_cast<double>(engine() >> 11) * kUnitSpacing;
      }
      break;
    }
  }
  return u;
}

std::vector<double> ShiftedSobolPoint(std::uint64_t seed, std::uint32_t stream, long index,
                                      int dimensions) {
  TUMBLEDOCK_CHECK(index >= 0 && dimensions > 0,
                   "Sobol point " + std::to_string(index) + " in " + std::to_string(dimensions) + " dimensions");
  std::vector<double> u(static_cast<std::size_t>(dimensions), 0.0);
  if (index > 0) {
    // As the sobol sampler: seed(k) yields point k + 1, so point i ≥ 1 is seed(i − 1).
    boost::random::sobol engine(static_cast<std::size_t>(dimensions));
    engine.seed(static_cast<boost::uint_least64_t>(index - 1));
    for (int j = 0; j < dimensions; ++j) {
      u[static_cast<std::size_t>(j)] = static_cast<double>(engine() >> 11) * kUnitSpacing;
    }
  }
  for (int j = 0; j < dimensions; ++j) {
    double& x = u[static_cast<std::size_t>(j)];
    x += PhiloxUniform(seed, 0, static_cast<std::uint32_t>(j), stream);
    if (x >= 1.0) x -= 1.0;
  }
  return u;
}

CaseParameters CaseSampler::Case(long index) const {
  TUMBLEDOCK_CHECK(index >= 0 && index < design_.cases,
                   "case " + std::to_string(index) + " of " + std::to_string(design_.cases));
  if (design_.kind == CampaignKind::kSweep) {
    CaseParameters c;
    c.index = index;
    long rest = index;
    c.values.resize(design_.grid.size());
    for (std::size_t a = design_.grid.size(); a-- > 0;) {
      const long n = static_cast<long>(design_.grid[a].values.size());
      c.values[a] = NamedValue{design_.grid[a].name,
                               {design_.grid[a].values[static_cast<std::size_t>(rest % n)]}};
      rest /= n;
    }
    return c;
  }
  CaseParameters c = ParametersAtUnitPoint(design_.parameters, UnitPoint(index));
  c.index = index;
  return c;
}

CaseParameters ParametersAtUnitPoint(const std::vector<ParameterDistribution>& parameters,
                                     const std::vector<double>& u) {
  int dimensions = 0;
  for (const ParameterDistribution& p : parameters) dimensions += p.Dimensions();
  TUMBLEDOCK_CHECK(static_cast<int>(u.size()) == dimensions,
                   "a unit point of " + std::to_string(u.size()) + " coordinates for " +
                       std::to_string(dimensions) + " dimensions");
  CaseParameters c;
  std::size_t d = 0;
  for (const ParameterDistribution& p : parameters) {
    NamedValue v{p.name, {}};
    switch (p.kind) {
      case DistributionKind::kUniform:
        v.value = {p.min + u[d] * (p.max - p.min)};
        break;
      case DistributionKind::kNormal:
        for (int k = 0; k < p.size; ++k) {
          const std::size_t kk = static_cast<std::size_t>(k);
          v.value.push_back(p.mean[kk] + p.sigma[kk] * NormalQuantile(u[d + kk]));
        }
        break;
      case DistributionKind::kSphere: {
        const double z = 1.0 - 2.0 * u[d];
        const double phi = kTwoPi * u[d + 1];
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        v.value = {rho * std::cos(phi), rho * std::sin(phi), z};
        break;
      }
      case DistributionKind::kFixed:
        v.value = p.value;
        break;
    }
    d += static_cast<std::size_t>(p.Dimensions());
    c.values.push_back(std::move(v));
  }
  return c;
}

std::vector<std::string> UnitCoordinateNames(const std::vector<ParameterDistribution>& parameters) {
  std::vector<std::string> names;
  for (const ParameterDistribution& p : parameters) {
    switch (p.kind) {
      case DistributionKind::kUniform: names.push_back(p.name); break;
      case DistributionKind::kNormal:
        if (p.size == 1) {
          names.push_back(p.name);
        } else {
          for (const char* axis : {"[x]", "[y]", "[z]"}) names.push_back(p.name + axis);
        }
        break;
      case DistributionKind::kSphere:
        names.push_back(p.name + "[polar]");
        names.push_back(p.name + "[azimuth]");
        break;
      case DistributionKind::kFixed: break;
    }
  }
  return names;
}

}  // namespace tumbledock::analysis
