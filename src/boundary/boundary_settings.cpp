#include "boundary/boundary_settings.h"

#include <Eigen/Eigenvalues>

#include "analysis/sampling.h"

namespace tumbledock::boundary {

const char* ToString(BoundaryDesign design) {
  switch (design) {
    case BoundaryDesign::kGrid: return "grid";
    case BoundaryDesign::kSobol: return "sobol";
    case BoundaryDesign::kLatinHypercube: return "lhs";
  }
  return "unknown";
}

const std::vector<std::string>& BoundaryCoordinateNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const scenario::CaseParameterInfo& p : scenario::CaseParameterCatalogue()) {
      if (p.boundary_coordinate) n.push_back(p.name);
    }
    return n;
  }();
  return names;
}

SurfaceModelSpec BoundarySpec::SurfaceModel(const scenario::SimulationSpec& base) const {
  SurfaceModelSpec m;
  m.kind = fit.model;
  m.degree = fit.degree;
  m.max_exponents = fit.max_exponents;
  for (std::size_t j = 0; j < coordinates.size(); ++j) {
    m.coordinates.push_back({coordinates[j].name, coordinates[j].min, coordinates[j].max});
    if (coordinates[j].name == "misalignment_mm") m.misalignment_coordinate = static_cast<int>(j);
  }
  m.fixed_misalignment_mm = base.plant.chaser.thrust_offset_C.norm() * 1e3;
  m.wheel_momentum_max = wheel_momentum_max;
  // The tracking bound over all spin directions: λ_max(I_C)·|w| (MODEL.md).
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig(base.plant.chaser.inertia_C);
  m.chaser_inertia = eig.eigenvalues().maxCoeff();
  return m;
}

std::vector<std::vector<double>> BoundarySpec::PointCoordinates(std::uint64_t seed) const {
  analysis::CampaignDesign d;
  d.seed = seed;
  if (design == BoundaryDesign::kGrid) {
    d.kind = analysis::CampaignKind::kSweep;
    d.cases = 1;
    for (const BoundaryCoordinate& c : coordinates) {
      analysis::GridAxis axis;
      axis.name = c.name;
      for (long k = 0; k < c.points; ++k) {
        axis.values.push_back(c.points == 1 ? 0.5 * (c.min + c.max)
                                            : c.min + (c.max - c.min) * static_cast<double>(k) /
                                                          static_cast<double>(c.points - 1));
      }
      d.cases *= c.points;
      d.grid.push_back(axis);
    }
  } else {
    d.kind = analysis::CampaignKind::kMonteCarlo;
    d.cases = points;
    d.sampling = design == BoundaryDesign::kSobol ? analysis::Sampling::kSobol
                                                  : analysis::Sampling::kLatinHypercube;
    for (const BoundaryCoordinate& c : coordinates) {
      analysis::ParameterDistribution p;
      p.name = c.name;
      p.kind = analysis::DistributionKind::kUniform;
      p.min = c.min;
      p.max = c.max;
      d.parameters.push_back(p);
    }
  }
  const analysis::CaseSampler sampler(d);
  std::vector<std::vector<double>> out;
  for (long i = 0; i < d.cases; ++i) {
    const scenario::CaseParameters cp = sampler.Case(i);
    std::vector<double> z;
    for (const BoundaryCoordinate& c : coordinates) z.push_back(cp.Find(c.name)->at(0));
    out.push_back(z);
  }
  return out;
}

}  // namespace tumbledock::boundary
