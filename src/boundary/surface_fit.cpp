#include "boundary/surface_fit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/constants.h"

namespace tumbledock::boundary {
namespace {


/// Exponent vectors of the monomials of total degree ≤ p in D variables, graded (degree 0, 1, ...)
/// and, within a degree, lexicographic with the first variable's exponent descending.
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
    if (m.degree > 12) throw std::invalid_argument("surface fit: polynomial degree above 12");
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

/// d [mm] of a point: its misalignment coordinate, or the study's fixed value.
double Misalignment(const SurfaceModelSpec& m, const std::vector<double>& z) {
  return m.misalignment_coordinate >= 0 ? z[static_cast<std::size_t>(m.misalignment_coordinate)]
                                        : m.fixed_misalignment_mm;
}

/// What every residual of one fit shares: the model, the monomials, the scaling.
struct ModelData {
  SurfaceModelSpec spec;
  std::vector<std::vector<int>> monomials;
  /// Physical model: the terms ẑ_j^p that modulate a and b (coordinate j, power p), in order.
  struct Modulation {
    int coordinate;
    int power;
  };
  std::vector<Modulation> modulations;

  explicit ModelData(const SurfaceModelSpec& s) : spec(s) {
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

  std::vector<double> Scaled(const std::vector<double>& z) const {
    std::vector<double> zh(z.size());
    for (std::size_t j = 0; j < z.size(); ++j) {
      const CoordinateRange& c = spec.coordinates[j];
      zh[j] = 2.0 * (z[j] - c.min) / (c.max - c.min) - 1.0;
    }
    return zh;
  }

  int Count() const {
    return spec.kind == SurfaceModelKind::kPolynomial
               ? static_cast<int>(monomials.size())
               : 3 + 2 * static_cast<int>(modulations.size());
  }

  template <typename T>
  bool Evaluate(const std::vector<double>& zh, const std::vector<double>& z, const T* theta,
                T* omega_deg_s) const {
    if (spec.kind == SurfaceModelKind::kPolynomial) {
      T sum = T(0.0);
      for (std::size_t k = 0; k < monomials.size(); ++k) {
        double term = 1.0;
        for (std::size_t j = 0; j < zh.size(); ++j) {
          for (int p = 0; p < monomials[k][j]; ++p) term *= zh[j];
        }
        sum += theta[k] * term;
      }
      *omega_deg_s = sum;
      return true;
    }
    T a = theta[0];
    T b = theta[1];
    for (std::size_t k = 0; k < modulations.size(); ++k) {
      const double term = std::pow(zh[static_cast<std::size_t>(modulations[k].coordinate)],
                                   modulations[k].power);
      a += theta[3 + 2 * k] * term;
      b += theta[4 + 2 * k] * term;
    }
    const double d_mm = Misalignment(spec, z);
    // What the approach impulse's torque leaves of H_max (c·d: the impulse m·Δv acting d off the
    // centre of mass, independent of the spin); nothing left: saturated at any spin.
    const T H = spec.wheel_momentum_max - theta[2] * d_mm;
    if (!(H > T(0.0))) {
      *omega_deg_s = T(0.0);
      return true;
    }
    // Two peaks, the first to reach H' sets ω_crit: the acquisition's overshoot a·I·ω (early,
    // before the misalignment load has grown) and the settled tracking momentum I·ω plus the
    // load b·d·ω² accumulated over the approach (late).
    const double I = spec.chaser_inertia;
    const T aI = a * I;
    if (!(aI > T(0.0))) return false;
    const T acquisition = H / aI;
    const T disc = I * I + 4.0 * H * d_mm * b;
    if (!(disc > T(0.0))) return false;
    const T den = I + sqrt(disc);
    if (!(den > T(0.0))) return false;
    const T load = 2.0 * H / den;
    *omega_deg_s = kRadToDeg * (acquisition < load ? acquisition : load);
    return true;
  }
};

struct PointResidual {
  const ModelData* model;
  std::vector<double> zh, z;
  double omega;
  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    T value;
    if (!model->Evaluate(zh, z, parameters[0], &value)) return false;
    residual[0] = value - T(omega);
    return true;
  }
};

Eigen::VectorXd InitialGuess(const ModelData& m, const std::vector<std::vector<double>>& z,
                             const std::vector<double>& omega) {
  const int P = m.Count();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(P);
  if (m.spec.kind == SurfaceModelKind::kPolynomial) {
    double mean = 0.0;
    for (double w : omega) mean += w;
    theta[0] = mean / static_cast<double>(omega.size());
    return theta;
  }
  // a₀ from the point of least misalignment (the acquisition peak H = a·I·ω there), at least a
  // little above 1 so that the acquisition branch starts active where it should be (at a₀ = 1 it
  // never is below the load branch, and a would get no gradient); b₀ from H = I·ω + b·d·ω²,
  // averaged over the points with d > 0.
  const double H = m.spec.wheel_momentum_max, I = m.spec.chaser_inertia;
  std::size_t least = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (Misalignment(m.spec, z[i]) < Misalignment(m.spec, z[least])) least = i;
  }
  theta[0] = omega[least] > 0 ? std::max(1.01, H / (I * omega[least] / kRadToDeg)) : 1.2;
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double d = Misalignment(m.spec, z[i]);
    const double w = omega[i] / kRadToDeg;
    if (d > 0 && w > 0) {
      sum += std::max(0.0, (H - I * w) / (d * w * w));
      ++count;
    }
  }
  theta[1] = count > 0 ? sum / count : 1.0;
  return theta;
}

struct CoreFit {
  Eigen::VectorXd theta;
  ceres::Solver::Summary summary;
  std::unique_ptr<ceres::Problem> problem;
};

CoreFit Solve(const ModelData& m, const std::vector<std::vector<double>>& z,
              const std::vector<double>& omega, const FitSettings& settings) {
  CoreFit fit;
  fit.theta = InitialGuess(m, z, omega);
  fit.problem = std::make_unique<ceres::Problem>();
  ceres::LossFunction* loss = nullptr;
  if (settings.loss == LossKind::kHuber) loss = new ceres::HuberLoss(settings.loss_scale);
  if (settings.loss == LossKind::kCauchy) loss = new ceres::CauchyLoss(settings.loss_scale);
  for (std::size_t i = 0; i < z.size(); ++i) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<PointResidual, 8>(
        new PointResidual{&m, m.Scaled(z[i]), z[i], omega[i]});
    cost->AddParameterBlock(m.Count());
    cost->SetNumResiduals(1);
    fit.problem->AddResidualBlock(cost, loss, fit.theta.data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = settings.max_iterations;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solve(options, fit.problem.get(), &fit.summary);
  return fit;
}

}  // namespace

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

SurfaceFit FitSurface(const SurfaceModelSpec& model, const std::vector<std::vector<double>>& z,
                      const std::vector<double>& omega, const FitSettings& settings) {
  const ModelData m(model);
  const int P = m.Count();
  const int n = static_cast<int>(z.size());
  if (omega.size() != z.size()) throw std::invalid_argument("surface fit: z and omega sizes differ");
  for (const std::vector<double>& zi : z) {
    if (zi.size() != model.coordinates.size()) {
      throw std::invalid_argument("surface fit: a point has the wrong number of coordinates");
    }
  }
  if (n < P) {
    throw std::invalid_argument("surface fit: " + std::to_string(n) + " points cannot determine " +
                                std::to_string(P) + " coefficients of the " + ToString(model.kind) +
                                " model; add points or lower the degree");
  }
  SurfaceFit out;
  out.model = model;
  out.coefficient_names = model.CoefficientNames();
  out.points = n;

  CoreFit core = Solve(m, z, omega, settings);
  out.coefficients = core.theta;
  out.iterations = static_cast<int>(core.summary.iterations.size());
  out.converged = core.summary.termination_type == ceres::CONVERGENCE;
  out.termination = std::string(ceres::TerminationTypeToString(core.summary.termination_type)) +
                    ": " + core.summary.message;

  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = PredictSurface(model, out.coefficients, z[static_cast<std::size_t>(i)]) -
                     omega[static_cast<std::size_t>(i)];
    sum_sq += r * r;
    out.max_residual = std::max(out.max_residual, std::abs(r));
    if (!std::isfinite(r)) out.max_residual = r;
  }
  out.rms_residual = std::sqrt(sum_sq / n);

  if (n > P) {
    out.residual_sigma = std::sqrt(sum_sq / (n - P));
    ceres::Covariance::Options copt;
    copt.algorithm_type = ceres::DENSE_SVD;
    copt.num_threads = 1;
    ceres::Covariance covariance(copt);
    // The problem refers to core.theta (the same values as out.coefficients).
    const double* block = core.theta.data();
    std::vector<std::pair<const double*, const double*>> blocks = {{block, block}};
    if (covariance.Compute(blocks, core.problem.get())) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(P, P);
      covariance.GetCovarianceBlock(block, block, c.data());
      out.covariance = Eigen::MatrixXd(c) * (out.residual_sigma * out.residual_sigma);
      out.covariance_message = "(J^T J)^-1 scaled by s^2 = sum r^2/(n - P)";
    } else {
      out.covariance_message = "Jacobian rank-deficient at the solution: no covariance";
    }
  } else {
    out.covariance_message = "n = P: no residual degrees of freedom, no covariance";
  }

  // k-fold cross-validation.
  int k = settings.cv_folds;
  if (k >= 2) {
    k = std::min(k, n);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::mt19937_64 rng(settings.seed);  // its sequence is fixed by the standard
    for (int i = n - 1; i > 0; --i) {
      const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
      std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
    }
    std::vector<int> fold(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) fold[static_cast<std::size_t>(order[static_cast<std::size_t>(p)])] = p % k;
    double cv_sum = 0.0;
    bool ok = true;
    for (int f = 0; f < k && ok; ++f) {
      std::vector<std::vector<double>> zt;
      std::vector<double> wt;
      for (int i = 0; i < n; ++i) {
        if (fold[static_cast<std::size_t>(i)] != f) {
          zt.push_back(z[static_cast<std::size_t>(i)]);
          wt.push_back(omega[static_cast<std::size_t>(i)]);
        }
      }
      if (static_cast<int>(zt.size()) < P) {
        ok = false;
        out.cv_message = "a training fold has " + std::to_string(zt.size()) + " points for " +
                         std::to_string(P) + " coefficients";
        break;
      }
      const CoreFit part = Solve(m, zt, wt, settings);
      for (int i = 0; i < n; ++i) {
        if (fold[static_cast<std::size_t>(i)] != f) continue;
        const double e = PredictSurface(model, part.theta, z[static_cast<std::size_t>(i)]) -
                         omega[static_cast<std::size_t>(i)];
        if (!std::isfinite(e)) {
          ok = false;
          out.cv_message = "a held-out point is outside the model's domain";
          break;
        }
        cv_sum += e * e;
      }
    }
    if (ok) {
      out.cv_rms = std::sqrt(cv_sum / n);
      out.cv_folds = k;
      out.cv_message = std::to_string(k) + "-fold, folds by a seeded permutation";
    }
  } else {
    out.cv_message = "not requested";
  }
  return out;
}

}  // namespace tumbledock::boundary
