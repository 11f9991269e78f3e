// The models of a boundary surface (surface_fit.h): their checks, the monomial basis and the
// modulation terms, the coefficients' names and the model's value at a point.
#include <functional>
#include <limits>
#include <stdexcept>

#include "boundary/surface_fit_internal.h"

namespace tumbledock::boundary {
namespace internal {

std::vector<std::vector<int>> Monomials(int dimensions, int degree) {
  std::vector<std::vector<int>> all;
  std::vector<int> e(static_cast<std::size_t>(dimensions), 0);
  for (int total = 0; total <= degree; ++total) {
    // Enumerate compositions of `total` into D parts.
    std::function<void(int, int)> rec = [&](int j, int left) {
      if (j == dimensions - 1) {
        e[static_cast<std::size_t>(j)] = left;
        all.push_back(e);
        return;
      }
      for (int k = left; k >= 0; --k) {
        e[static_cast<std::size_t>(j)] = k;
        rec(j + 1, left - k);
      }
    };
    if (dimensions == 0) {
      if (total == 0) all.push_back({});
    } else {
      rec(0, total);
    }
  }
  return all;
}

void CheckModel(const SurfaceModelSpec& m) {
  if (m.coordinates.empty()) throw std::invalid_argument("surface fit: no coordinates");
  for (const CoordinateRange& c : m.coordinates) {
    if (!(std::isfinite(c.min) && std::isfinite(c.max) && c.max > c.min)) {
      throw std::invalid_argument("surface fit: coordinate " + c.name +
                                  " needs a range with max > min");
    }
  }
  if (m.kind == SurfaceModelKind::kPolynomial) {
    if (m.degree < 0) {
      throw std::invalid_argument("surface fit: polynomial degree must be >= 0, got " +
                                  std::to_string(m.degree));
    }
    if (m.degree > kMaxPolynomialDegree) {
      throw std::invalid_argument("surface fit: polynomial degree above " +
                                  std::to_string(kMaxPolynomialDegree));
    }
    if (!m.max_exponents.empty() && m.max_exponents.size() != m.coordinates.size()) {
      throw std::invalid_argument("surface fit: one exponent cap per coordinate needed");
    }
  } else {
    const int D = static_cast<int>(m.coordinates.size());
    if (m.misalignment_coordinate >= D) {
      throw std::invalid_argument("surface fit: misalignment coordinate index out of range");
    }
    if (!(m.wheel_momentum_max > 0 && m.chaser_inertia > 0)) {
      throw std::invalid_argument("surface fit: physical model needs H_max > 0 and I > 0");
    }
    if (!m.max_exponents.empty() && m.max_exponents.size() != m.coordinates.size()) {
      throw std::invalid_argument("surface fit: one modulation degree per coordinate needed");
    }
    for (int degree : m.max_exponents) {
      if (degree > kMaxModulationDegree) {
        throw std::invalid_argument("surface fit: a modulation degree above " +
                                    std::to_string(kMaxModulationDegree));
      }
    }
  }
}

ModelData::ModelData(const SurfaceModelSpec& s) : spec(s) {
  CheckModel(s);
  const int D = static_cast<int>(s.coordinates.size());
  if (s.kind == SurfaceModelKind::kPolynomial) {
    for (const std::vector<int>& e : Monomials(D, s.degree)) {
      bool within = true;
      for (std::size_t j = 0; j < s.max_exponents.size(); ++j) {
        within = within && (s.max_exponents[j] < 0 || e[j] <= s.max_exponents[j]);
      }
      if (within) monomials.push_back(e);
    }
  } else {
    for (int j = 0; j < D; ++j) {
      if (j == s.misalignment_coordinate) continue;
      const int degree = s.max_exponents.empty() || s.max_exponents[static_cast<std::size_t>(j)] < 0
                             ? 1
                             : s.max_exponents[static_cast<std::size_t>(j)];
      for (int p = 1; p <= degree; ++p) modulations.push_back({j, p});
    }
  }
}

std::vector<double> ModelData::Scaled(const std::vector<double>& z) const {
  std::vector<double> zh(z.size());
  for (std::size_t j = 0; j < z.size(); ++j) {
    const CoordinateRange& c = spec.coordinates[j];
    zh[j] = 2.0 * (z[j] - c.min) / (c.max - c.min) - 1.0;
  }
  return zh;
}

}  // namespace internal

using internal::ModelData;

const char* ToString(SurfaceModelKind kind) {
  switch (kind) {
    case SurfaceModelKind::kPolynomial: return "polynomial";
    case SurfaceModelKind::kTrackingPlusMisalignment: return "tracking_plus_misalignment";
  }
  return "unknown";
}

const char* ToString(LossKind kind) {
  switch (kind) {
    case LossKind::kSquared: return "squared";
    case LossKind::kHuber: return "huber";
    case LossKind::kCauchy: return "cauchy";
  }
  return "unknown";
}

int SurfaceModelSpec::CoefficientCount() const { return ModelData(*this).Count(); }

std::vector<std::string> SurfaceModelSpec::CoefficientNames() const {
  const ModelData m(*this);
  std::vector<std::string> names;
  if (kind == SurfaceModelKind::kPolynomial) {
    for (const std::vector<int>& e : m.monomials) {
      std::string name;
      for (std::size_t j = 0; j < e.size(); ++j) {
        if (e[j] == 0) continue;
        if (!name.empty()) name += "*";
        name += coordinates[j].name;
        if (e[j] > 1) {
          name += '^';  // appended piecewise: GCC 12's -Wrestrict misfires on "^" + string
          name += std::to_string(e[j]);
        }
      }
      names.push_back(name.empty() ? "1" : name);
    }
    return names;
  }
  names = {"a0", "b0", "c0"};
  for (const ModelData::Modulation& t : m.modulations) {
    std::string term = coordinates[static_cast<std::size_t>(t.coordinate)].name;
    if (t.power > 1) {
      term += '^';
      term += std::to_string(t.power);
    }
    names.push_back("a_" + term);
    names.push_back("b_" + term);
  }
  return names;
}

double PredictSurface(const SurfaceModelSpec& model, const Eigen::VectorXd& coefficients,
                      const std::vector<double>& z) {
  const ModelData m(model);
  if (coefficients.size() != m.Count() || z.size() != model.coordinates.size()) {
    throw std::invalid_argument("PredictSurface: sizes do not match the model");
  }
  double value = 0.0;
  if (!m.Evaluate(m.Scaled(z), z, coefficients.data(), &value)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return value;
}

}  // namespace tumbledock::boundary
