// Ceres surface fits on synthetic boundaries with known coefficients and known noise.
#include "boundary/surface_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/constants.h"

namespace tumbledock::boundary {
namespace {

/// Normal deviates by Box–Muller on mt19937_64 (both fully specified by the standard, so the test
/// data are the same everywhere; independent of the code under test).
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : rng_(seed) {}
  double Uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double Normal() {
    const double u1 = 1.0 - Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }

 private:
  std::mt19937_64 rng_;
};

SurfaceModelSpec Polynomial2D(int degree) {
  SurfaceModelSpec m;
  m.kind = SurfaceModelKind::kPolynomial;
  m.degree = degree;
  m.coordinates = {{"misalignment_mm", 0.0, 15.0}, {"R_wheel", 120.0, 200.0}};
  return m;
}

/// The exact polynomial in scaled coordinates ẑ = 2(z − min)/(max − min) − 1, written out
/// independently of the code's monomial order: 20 − 3ẑ₀ + 0.5ẑ₁ + 0.8ẑ₀² − 0.2ẑ₀ẑ₁ + 0.1ẑ₁².
double TruePolynomial(const std::vector<double>& z) {
  const double x = 2 * z[0] / 15.0 - 1, y = 2 * (z[1] - 120.0) / 80.0 - 1;
  return 20 - 3 * x + 0.5 * y + 0.8 * x * x - 0.2 * x * y + 0.1 * y * y;
}

void Sample(Noise& noise, int n, double sigma, std::vector<std::vector<double>>* z,
            std::vector<double>* w, double (*truth)(const std::vector<double>&)) {
  z->clear();
  w->clear();
  for (int i = 0; i < n; ++i) {
    std::vector<double> p = {15.0 * noise.Uniform(), 120.0 + 80.0 * noise.Uniform()};
    w->push_back(truth(p) + sigma * noise.Normal());
    z->push_back(p);
  }
}

/// The coefficient vector in the code's order, matched by name (so the test does not assume it).
Eigen::VectorXd TrueCoefficients(const SurfaceModelSpec& m) {
  const std::vector<std::string> names = m.CoefficientNames();
  Eigen::VectorXd t(static_cast<int>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string& n = names[k];
    t[static_cast<int>(k)] = n == "1" ? 20 : n == "misalignment_mm" ? -3 : n == "R_wheel" ? 0.5
                           : n == "misalignment_mm^2" ? 0.8 : n == "misalignment_mm*R_wheel" ? -0.2
                           : n == "R_wheel^2" ? 0.1 : std::nan("");
  }
  return t;
}

TEST(SurfaceFit, PolynomialRecoversExactCoefficientsWithoutNoise) {
  Noise noise(7);
  std::vector<std::vector<double>> z;
  std::vector<double> w;
  Sample(noise, 12, 0.0, &z, &w, TruePolynomial);
  const SurfaceModelSpec m = Polynomial2D(2);
  ASSERT_EQ(m.CoefficientCount(), 6);
  const SurfaceFit fit = FitSurface(m, z, w);
  const Eigen::VectorXd truth = TrueCoefficients(m);
  ASSERT_TRUE(truth.allFinite()) << "unexpected coefficient names";
  // Linear least squares by QR: round-off level.
  EXPECT_LT((fit.coefficients - truth).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(fit.rms_residual, 1e-9);
  EXPECT_FALSE(fit.termination.empty());
}

TEST(SurfaceFit, PolynomialCovarianceMatchesTheNoiseOverManySeeds) {
  // Standardised errors (θ̂_k − θ_k)/√C_kk over 300 noisy data sets: with the covariance scaled by
  // s², they follow Student's t with n − P = 34 degrees of freedom, so E[z²] = 34/32 = 1.0625.
  // 1800 values of z² (variance ≈ 2.3) give a standard error ≈ 0.036: accept [0.92, 1.21] (4σ).
  const SurfaceModelSpec m = Polynomial2D(2);
  const Eigen::VectorXd truth = TrueCoefficients(m);
  const double sigma = 0.05;
  double sum_z2 = 0.0;
  int count = 0, outside_3sigma = 0;
  FitSettings settings;
  settings.cv_folds = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Noise noise(seed);
    std::vector<std::vector<double>> z;
    std::vector<double> w;
    Sample(noise, 40, sigma, &z, &w, TruePolynomial);
    const SurfaceFit fit = FitSurface(m, z, w, settings);
    ASSERT_TRUE(fit.covariance.has_value()) << fit.covariance_message;
    for (int k = 0; k < truth.size(); ++k) {
      const double zk = (fit.coefficients[k] - truth[k]) / std::sqrt((*fit.covariance)(k, k));
      sum_z2 += zk * zk;
      outside_3sigma += std::abs(zk) > 3.0;
      ++count;
    }
    // s estimates σ: a χ² with 34 dof has relative spread ≈ 12%; 5 of those bound it.
    EXPECT_NEAR(fit.residual_sigma, sigma, 0.6 * sigma) << "seed " << seed;
  }
  const double mean_z2 = sum_z2 / count;
  EXPECT_GT(mean_z2, 0.92);
  EXPECT_LT(mean_z2, 1.21);
  // t₃₄ beyond ±3: 0.5%; 9 of 1800 expected, 30 would be 7σ of a binomial.
  EXPECT_LT(outside_3sigma, 30);
}

TEST(SurfaceFit, CrossValidationDetectsUnderfitting) {
  Noise noise(11);
  std::vector<std::vector<double>> z;
  std::vector<double> w;
  const double sigma = 0.05;
  Sample(noise, 40, sigma, &z, &w, TruePolynomial);
  FitSettings settings;
  settings.cv_folds = 5;
  const SurfaceFit right = FitSurface(Polynomial2D(2), z, w, settings);
  const SurfaceFit under = FitSurface(Polynomial2D(1), z, w, settings);
  ASSERT_TRUE(right.cv_rms && under.cv_rms) << right.cv_message << under.cv_message;
  // The right model predicts held-out points at the noise level (plus the estimate's own error,
  // ≈ √(P/n) ≈ 0.4σ); the plane misses the curvature 0.8ẑ₀² (≈ 0.3 deg/s rms).
  EXPECT_GT(*right.cv_rms, 0.7 * sigma);
  EXPECT_LT(*right.cv_rms, 1.6 * sigma);
  EXPECT_GT(*under.cv_rms, 4.0 * sigma);
  EXPECT_GE(*right.cv_rms, right.rms_residual * 0.99);
}

/// The physical model written out independently: a = 1.1 + 0.05ẑ_R, b = 3 + 0.4ẑ_R (N·m·s per mm
/// per (rad/s)²), c = 0.04 N·m·s/mm, H_max = 1, I = 2.2; ω_crit is the smaller of the roots of
/// a·I·ω = H' (the acquisition peak) and I·ω + b·d·ω² = H' (the settled tracking plus the load).
double TruePhysical(const std::vector<double>& z) {
  const double r = 2 * (z[1] - 120.0) / 80.0 - 1;
  const double a = 1.1 + 0.05 * r, b = 3.0 + 0.4 * r, d = z[0], H = 1.0 - 0.04 * d, I = 2.2;
  const double acquisition = H / (a * I);
  const double load = d > 0 ? (-I + std::sqrt(I * I + 4 * b * d * H)) / (2 * b * d) : H / I;
  return std::min(acquisition, load) * kRadToDeg;
}

SurfaceModelSpec Physical() {
  SurfaceModelSpec m;
  m.kind = SurfaceModelKind::kTrackingPlusMisalignment;
  m.coordinates = {{"misalignment_mm", 0.0, 15.0}, {"R_wheel", 120.0, 200.0}};
  m.misalignment_coordinate = 0;
  m.wheel_momentum_max = 1.0;
  m.chaser_inertia = 2.2;
  return m;
}

/// `n` random points plus points at d = 0 (where the acquisition peak decides and a is
/// determined) and d = 0.05 mm (still the acquisition: the branches meet at d ≈ 0.18 mm here).
void SamplePhysical(Noise& noise, int n, double sigma, std::vector<std::vector<double>>* z,
                    std::vector<double>* w) {
  Sample(noise, n, sigma, z, w, TruePhysical);
  for (double d : {0.0, 0.05}) {
    for (double R : {120.0, 160.0, 200.0}) {
      z->push_back({d, R});
      w->push_back(TruePhysical(z->back()) + sigma * noise.Normal());
    }
  }
}

TEST(SurfaceFit, PhysicalModelRecoversItsCoefficients) {
  const SurfaceModelSpec m = Physical();
  const std::vector<std::string> names = m.CoefficientNames();
  ASSERT_EQ(names, (std::vector<std::string>{"a0", "b0", "c0", "a_R_wheel", "b_R_wheel"}));
  Eigen::VectorXd truth(5);
  truth << 1.1, 3.0, 0.04, 0.05, 0.4;
  {
    Noise noise(3);
    std::vector<std::vector<double>> z;
    std::vector<double> w;
    SamplePhysical(noise, 20, 0.0, &z, &w);
    const SurfaceFit fit = FitSurface(m, z, w);
    EXPECT_TRUE(fit.converged) << fit.termination;
    // Nonlinear, but exact data: Ceres converges to the truth within its tolerances.
    EXPECT_LT((fit.coefficients - truth).cwiseAbs().maxCoeff(), 1e-6) << fit.coefficients.transpose();
    // At d = 0 the model is the acquisition bound H/(a·I); far out the load branch decides.
    EXPECT_NEAR(PredictSurface(m, fit.coefficients, {0.0, 160.0}),
                1.0 / (1.1 * 2.2) * kRadToDeg, 1e-6);
    EXPECT_NEAR(PredictSurface(m, fit.coefficients, {9.0, 130.0}), TruePhysical({9.0, 130.0}), 1e-6);
  }
  // Noisy (σ = 0.1 deg/s): each coefficient within 3.5 of its standard errors (a 99.95% band).
  int outside = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Noise noise(100 + seed);
    std::vector<std::vector<double>> z;
    std::vector<double> w;
    SamplePhysical(noise, 30, 0.1, &z, &w);
    const SurfaceFit fit = FitSurface(m, z, w);
    ASSERT_TRUE(fit.covariance.has_value());
    for (int k = 0; k < 5; ++k) {
      outside += std::abs(fit.coefficients[k] - truth[k]) > 3.5 * std::sqrt((*fit.covariance)(k, k));
    }
  }
  EXPECT_LE(outside, 1);
}

/// A modulation of degree 2 follows an extremum inside the range (the inertia ratio of an
/// axisymmetric debris: the sphere, k = 1, is the worst); degree 1 cannot. Truth: b = 3 + 2·(k − 1)²
/// with ẑ = (k − 1.75)/1.25, i.e. b = 3 + 2·(1.25ẑ + 0.75)² = 4.125 + 3.75ẑ + 3.125ẑ²; a = 1.2.
TEST(SurfaceFit, PhysicalModelWithAQuadraticModulationFollowsAnInteriorExtremum) {
  SurfaceModelSpec m;
  m.kind = SurfaceModelKind::kTrackingPlusMisalignment;
  m.coordinates = {{"inertia_ratio", 0.5, 3.0}, {"misalignment_mm", 0.0, 3.0}};
  m.misalignment_coordinate = 1;
  m.wheel_momentum_max = 1.0;
  m.chaser_inertia = 2.2;
  auto truth = [](double k, double d) {
    const double b = 3 + 2 * (k - 1) * (k - 1), H = 1.0 - 0.1 * d, I = 2.2;
    const double load = d > 0 ? (-I + std::sqrt(I * I + 4 * b * d * H)) / (2 * b * d) : H / I;
    return std::min(H / (1.2 * I), load) * kRadToDeg;
  };
  std::vector<std::vector<double>> z;
  std::vector<double> w;
  for (double k : {0.5, 1.0, 1.5, 2.0, 3.0}) {
    for (double d : {0.0, 0.75, 1.5, 2.25, 3.0}) {
      z.push_back({k, d});
      w.push_back(truth(k, d));
    }
  }
  m.max_exponents = {2, -1};
  ASSERT_EQ(m.CoefficientNames(), (std::vector<std::string>{"a0", "b0", "c0", "a_inertia_ratio",
                                                            "b_inertia_ratio", "a_inertia_ratio^2",
                                                            "b_inertia_ratio^2"}));
  const SurfaceFit quadratic = FitSurface(m, z, w);
  EXPECT_LT(quadratic.max_residual, 1e-6) << quadratic.coefficients.transpose();
  const std::vector<std::string> names = quadratic.coefficient_names;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double expected = names[k] == "a0" ? 1.2 : names[k] == "b0" ? 4.125 : names[k] == "c0" ? 0.1
                            : names[k] == "b_inertia_ratio" ? 3.75 : names[k] == "b_inertia_ratio^2" ? 3.125
                                                                                                      : 0.0;
    EXPECT_NEAR(quadratic.coefficients[static_cast<int>(k)], expected, 1e-5) << names[k];
  }
  m.max_exponents = {1, -1};
  const SurfaceFit linear = FitSurface(m, z, w);
  EXPECT_GT(linear.max_residual, 0.3);  // deg/s: a straight line through a valley misses it
}

TEST(SurfaceFit, RobustLossResistsAnOutlier) {
  Noise noise(5);
  std::vector<std::vector<double>> z;
  std::vector<double> w;
  Sample(noise, 30, 0.02, &z, &w, TruePolynomial);
  w[4] += 5.0;  // one point 250σ off (a failed inner search, say)
  const SurfaceModelSpec m = Polynomial2D(2);
  const Eigen::VectorXd truth = TrueCoefficients(m);
  FitSettings plain, huber;
  huber.loss = LossKind::kHuber;
  huber.loss_scale = 0.05;
  const double err_plain = (FitSurface(m, z, w, plain).coefficients - truth).norm();
  const double err_huber = (FitSurface(m, z, w, huber).coefficients - truth).norm();
  EXPECT_LT(err_huber, 0.2 * err_plain);
}

/// Exponent caps: degree 4 with d ≤ 4 and R̃ ≤ 1 leaves the 5 + 4 monomials d^0..4 and d^0..3·R̃
/// (not d^4·R̃: total degree 5), and a boundary quartic in d, linear in R̃, is recovered exactly
/// (no noise: to 1e-8 of coefficients of order 1–20, the solver's tolerance).
TEST(SurfaceFit, ExponentCapsKeepOnlyTheAllowedMonomials) {
  SurfaceModelSpec m = Polynomial2D(4);
  m.max_exponents = {4, 1};
  const std::vector<std::string> names = m.CoefficientNames();
  ASSERT_EQ(names.size(), 9u);
  for (const std::string& n : names) EXPECT_EQ(n.find("R_wheel^"), std::string::npos) << n;
  auto truth = [](const std::vector<double>& z) {
    const double x = 2 * z[0] / 15.0 - 1, y = 2 * (z[1] - 120.0) / 80.0 - 1;
    return 20 - 6 * x + 3 * x * x - 1.5 * x * x * x + 0.7 * x * x * x * x + 0.3 * y - 0.2 * x * y;
  };
  std::vector<std::vector<double>> z;
  std::vector<double> w;
  for (int i = 0; i <= 10; ++i) {
    for (double r : {120.0, 160.0, 200.0}) {
      z.push_back({1.5 * i, r});
      w.push_back(truth(z.back()));
    }
  }
  const SurfaceFit fit = FitSurface(m, z, w);
  EXPECT_LT(fit.max_residual, 1e-8);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double expected = names[k] == "1" ? 20 : names[k] == "misalignment_mm" ? -6
                            : names[k] == "misalignment_mm^2" ? 3 : names[k] == "misalignment_mm^3" ? -1.5
                            : names[k] == "misalignment_mm^4" ? 0.7 : names[k] == "R_wheel" ? 0.3
                            : names[k] == "misalignment_mm*R_wheel" ? -0.2 : 0.0;
    EXPECT_NEAR(fit.coefficients[static_cast<int>(k)], expected, 1e-8) << names[k];
  }
}

TEST(SurfaceFit, FewerPointsThanCoefficientsIsAClearError) {
  const std::vector<std::vector<double>> z = {{1, 130}, {2, 140}, {3, 150}};
  const std::vector<double> w = {20, 19, 18};
  try {
    FitSurface(Polynomial2D(2), z, w);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("3 points cannot determine 6 coefficients"),
              std::string::npos)
        << e.what();
  }
  SurfaceModelSpec negative = Polynomial2D(-1);
  EXPECT_THROW(negative.CoefficientCount(), std::invalid_argument);
  SurfaceModelSpec empty = Polynomial2D(1);
  empty.coordinates[1].max = empty.coordinates[1].min;
  EXPECT_THROW(FitSurface(empty, z, w), std::invalid_argument);
}

}  // namespace
}  // namespace tumbledock::boundary
