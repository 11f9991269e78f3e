// RK4 against what defines it: on dy/dt = λy one step is the degree-4 Taylor polynomial of
// e^{λh}; quadratures of cubics are exact (Simpson's rule); the observed global order on
// problems with closed-form solutions is 4.
#include "math/rk4.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/eigen_types.h"
#include "support/tolerances.h"

namespace tumbledock::math {
namespace {

using Vector1d = Eigen::Matrix<double, 1, 1>;
using Vector2d = Eigen::Matrix<double, 2, 1>;
using test_support::kRk4OrderHigh;
using test_support::kRk4OrderLow;

// Sums of a handful of O(1) terms: a few ulp.
constexpr double kRoundOff = 1e-14;

TEST(Rk4, OneStepOnLinearProblemIsFourthOrderTaylor) {
  const double lambda = -0.7, h = 0.3;
  const auto f = [&](double, const Vector1d& y) -> Vector1d { return lambda * y; };
  const Vector1d y1 = Rk4Step(f, 0.0, Vector1d(1.0), h);
  const double z = lambda * h;
  const double taylor = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
  EXPECT_NEAR(y1(0), taylor, kRoundOff);
}

TEST(Rk4, IntegratesCubicsInTimeExactly) {
  // dy/dt = 4t³ − 3t² + 2t − 1  ⇒  y(t) = t⁴ − t³ + t² − t; RK4 reduces to Simpson's rule, exact
  // for cubics, so any step size reproduces y at the step ends up to round-off.
  const auto f = [](double t, const Vector1d&) -> Vector1d {
    return Vector1d(4 * t * t * t - 3 * t * t + 2 * t - 1);
  };
  const auto exact = [](double t) { return t * t * t * t - t * t * t + t * t - t; };
  Vector1d y(exact(0.5));
  const double h = 0.75;
  for (int k = 0; k < 4; ++k) y = Rk4Step(f, 0.5 + k * h, y, h);
  EXPECT_NEAR(y(0), exact(0.5 + 4 * h), 1e-12) << "y = " << y(0);  // |y| ≈ 50: ~100 ulp
}

double OscillatorError(int steps) {
  // Harmonic oscillator x'' = −ω²x, x(0) = 1, x'(0) = 0 over t ∈ [0, 10].
  const double omega = 1.3;
  const auto f = [&](double, const Vector2d& y) -> Vector2d {
    return Vector2d(y(1), -omega * omega * y(0));
  };
  const double T = 10.0, h = T / steps;
  Vector2d y(1.0, 0.0);
  for (int k = 0; k < steps; ++k) y = Rk4Step(f, k * h, y, h);
  const Vector2d exact(std::cos(omega * T), -omega * std::sin(omega * T));
  return (y - exact).norm();
}

double RiccatiScalarError(int steps) {
  // Non-autonomous, nonlinear: dy/dt = −2t·y², y(0) = 1  ⇒  y = 1/(1 + t²), over t ∈ [0, 3].
  const auto f = [](double t, const Vector1d& y) -> Vector1d {
    return Vector1d(-2.0 * t * y(0) * y(0));
  };
  const double T = 3.0, h = T / steps;
  Vector1d y(1.0);
  for (int k = 0; k < steps; ++k) y = Rk4Step(f, k * h, y, h);
  return std::abs(y(0) - 1.0 / (1.0 + T * T));
}

template <class ErrorAt>
void ExpectOrderFour(const char* name, const ErrorAt& error_at, int base_steps) {
  const double e0 = error_at(base_steps);
  const double e1 = error_at(2 * base_steps);
  const double e2 = error_at(4 * base_steps);
  const double p1 = std::log2(e0 / e1), p2 = std::log2(e1 / e2);
  std::printf("[ measured ] RK4 %s: steps %d/%d/%d, errors %.3e/%.3e/%.3e, orders %.3f, %.3f\n",
              name, base_steps, 2 * base_steps, 4 * base_steps, e0, e1, e2, p1, p2);
  EXPECT_GE(p1, kRk4OrderLow) << name;
  EXPECT_LE(p1, kRk4OrderHigh) << name;
  EXPECT_GE(p2, kRk4OrderLow) << name;
  EXPECT_LE(p2, kRk4OrderHigh) << name;
}

TEST(Rk4, ObservedOrderIsFour) {
  ExpectOrderFour("harmonic oscillator", OscillatorError, 50);
  ExpectOrderFour("dy/dt = -2ty^2", RiccatiScalarError, 40);
}

}  // namespace
}  // namespace tumbledock::math
