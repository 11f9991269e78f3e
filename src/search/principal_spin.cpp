#include "search/principal_spin.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "search/worst_case.h"

namespace tumbledock::search {
namespace {

/// Principal moments closer than this (relative to the largest) span one eigenspace.
constexpr double kEqualMoments = 1e-6;
/// A direction this close to an eigenspace (1 − |P·u|) already lies in it; one with a component
/// this small has none.
constexpr double kAlreadyPrincipal = 1e-9;

}  // namespace

std::optional<Vector3d> PrincipalDirection(const Matrix3d& inertia, const Vector3d& direction,
                                           int group) {
  const double length = direction.norm();
  if (!(length > 0.0) || group < 0) return std::nullopt;
  const Vector3d u = direction / length;
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(inertia);
  const Vector3d moments = eig.eigenvalues();  // ascending
  const Matrix3d axes = eig.eigenvectors();
  const double scale = std::max(std::abs(moments[2]), 1e-300);
  // Eigenspaces: runs of equal moments (sorted, so a run is contiguous).
  int g = 0;
  for (int first = 0; first < 3; ++g) {
    int last = first;
    while (last + 1 < 3 && moments[last + 1] - moments[first] <= kEqualMoments * scale) ++last;
    if (g == group) {
      if (first == 0 && last == 2) return std::nullopt;  // spherical: every direction is principal
      Vector3d projection = Vector3d::Zero();
      for (int i = first; i <= last; ++i) projection += axes.col(i).dot(u) * axes.col(i);
      const double norm = projection.norm();
      if (norm <= kAlreadyPrincipal || 1.0 - norm <= kAlreadyPrincipal) return std::nullopt;
      return Vector3d(projection / norm);
    }
    first = last + 1;
  }
  return std::nullopt;
}

std::vector<OptimiseOptions::Projection> PrincipalSpinProjections(const scenario::SimulationSpec& base,
                                                                  const search::UncertainSet& set) {
  std::size_t offset = 0;
  bool searched = false;
  for (const search::SearchParameter& p : set.parameters) {
    if (!p.Searched()) continue;
    if (p.name == "debris_spin_direction" && p.shape == search::SearchShape::kDirection) {
      searched = true;
      break;
    }
    offset += static_cast<std::size_t>(p.Dimensions());
  }
  std::vector<OptimiseOptions::Projection> projections;
  if (!searched) return projections;
  for (int group = 0; group < 3; ++group) {
    projections.push_back([&base, &set, offset, group](const std::vector<double>& x)
                              -> std::optional<std::vector<double>> {
      const Vector3d v(x[offset], x[offset + 1], x[offset + 2]);
      const Matrix3d inertia = SpecAt(base, set, x, true).plant.debris.inertia_D;
      const std::optional<Vector3d> u = PrincipalDirection(inertia, v, group);
      if (!u) return std::nullopt;
      std::vector<double> y = x;
      for (int i = 0; i < 3; ++i) y[offset + static_cast<std::size_t>(i)] = (*u)[i];
      return y;
    });
  }
  return projections;
}

}  // namespace tumbledock::search
