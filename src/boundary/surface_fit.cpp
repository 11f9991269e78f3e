// The Ceres least-squares fit of a boundary surface (surface_fit.h): residuals with the robust
// loss, the initial guess, the solve, the residual statistics and the coefficients' covariance.
// The models are in surface_model.cpp, the cross-validation in surface_cross_validation.cpp.
#include "boundary/surface_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "boundary/surface_fit_internal.h"
#include "core/constants.h"

namespace tumbledock::boundary {
namespace internal {
namespace {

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

}  // namespace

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

}  // namespace internal

SurfaceFit FitSurface(const SurfaceModelSpec& model, const std::vector<std::vector<double>>& z,
                      const std::vector<double>& omega, const FitSettings& settings) {
  const internal::ModelData m(model);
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

  internal::CoreFit core = internal::Solve(m, z, omega, settings);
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

  internal::CrossValidate(m, z, omega, settings, out);
  return out;
}

}  // namespace tumbledock::boundary
