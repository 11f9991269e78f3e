#pragma once
/// Private to the surface fits (not installed): what their three files share.
///  * surface_model.cpp — the models of surface_fit.h: checks, monomial basis, modulation terms,
///    coefficient names, PredictSurface;
///  * surface_fit.cpp — the Ceres least-squares fit, its residuals and covariance (FitSurface);
///  * surface_cross_validation.cpp — k-fold cross-validation of a fit.
#include <ceres/ceres.h>

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "boundary/surface_fit.h"
#include "core/constants.h"

namespace tumbledock::boundary::internal {

/// Exponent vectors of the monomials of total degree ≤ p in D variables, graded (degree 0, 1, ...)
/// and, within a degree, lexicographic with the first variable's exponent descending.
std::vector<std::vector<int>> Monomials(int dimensions, int degree);

/// Throws std::invalid_argument for a malformed model (surface_fit.h: FitSurface).
void CheckModel(const SurfaceModelSpec& m);

/// d [mm] of a point: its misalignment coordinate, or the study's fixed value.
inline double Misalignment(const SurfaceModelSpec& m, const std::vector<double>& z) {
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

  /// Checks the model (CheckModel) and builds its basis.
  explicit ModelData(const SurfaceModelSpec& s);

  /// ẑ_j = 2·(z_j − min_j)/(max_j − min_j) − 1.
  std::vector<double> Scaled(const std::vector<double>& z) const;

  /// Number of coefficients P.
  int Count() const {
    return spec.kind == SurfaceModelKind::kPolynomial
               ? static_cast<int>(monomials.size())
               : 3 + 2 * static_cast<int>(modulations.size());
  }

  /// ω(z) [deg/s] for coefficients θ (T: double, or a Ceres Jet); false where the physical model
  /// is undefined. zh = Scaled(z).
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

/// One Ceres solve: the coefficients, Ceres' summary and the problem (which refers to `theta`,
/// for the covariance).
struct CoreFit {
  Eigen::VectorXd theta;
  ceres::Solver::Summary summary;
  std::unique_ptr<ceres::Problem> problem;
};

/// Least squares of ω_i at z_i from the model's initial guess (surface_fit.h: residuals, loss).
CoreFit Solve(const ModelData& m, const std::vector<std::vector<double>>& z,
              const std::vector<double>& omega, const FitSettings& settings);

/// settings.cv_folds-fold cross-validation of the fit of ω_i at z_i: fit.cv_rms, fit.cv_folds
/// and fit.cv_message (surface_fit.h).
void CrossValidate(const ModelData& m, const std::vector<std::vector<double>>& z,
                   const std::vector<double>& omega, const FitSettings& settings, SurfaceFit& fit);

}  // namespace tumbledock::boundary::internal
