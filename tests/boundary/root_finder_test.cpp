// The bracketing + Brent root finder on functions whose root is known in closed form.
#include "boundary/root_finder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tumbledock::boundary {
namespace {

// Brent stops when the bracket is below 2·x_tol (+ a few ulps): the root is within x_tol of b.
constexpr double kXTol = 1e-9;

RootSettings Settings(double lo, double hi, double x_min, double x_max) {
  RootSettings s;
  s.x_lo = lo;
  s.x_hi = hi;
  s.x_min = x_min;
  s.x_max = x_max;
  s.x_tolerance_abs = kXTol;
  s.max_evaluations = 100;
  return s;
}

TEST(RootFinder, CubeRootWithUpwardBracketing) {
  // x³ − 2 = 0 at 2^(1/3) ≈ 1.26, outside the initial [0, 1]: the upper end must move up.
  const RootResult r =
      FindSignChange([](double x) { return x * x * x - 2.0; }, Settings(0.0, 1.0, 0.0, 10.0));
  ASSERT_EQ(r.status, RootStatus::kConverged) << r.message;
  EXPECT_NEAR(r.root, std::cbrt(2.0), kXTol);
  EXPECT_LT(r.lower, r.upper);
  EXPECT_LE(r.lower, std::cbrt(2.0) + kXTol);
  EXPECT_GE(r.upper, std::cbrt(2.0) - kXTol);
  // Superlinear convergence on a smooth root: far fewer than bisection's ~33 steps.
  EXPECT_LE(r.evaluations, 15);
  EXPECT_EQ(static_cast<int>(r.history.size()), r.evaluations);
}

TEST(RootFinder, RootBelowTheInitialBracket) {
  // f ≥ 0 at x_lo = 0.5: the lower end must move down to reach the root 0.2.
  const RootResult r =
      FindSignChange([](double x) { return std::tanh(x - 0.2); }, Settings(0.5, 1.0, 0.0, 1.0));
  ASSERT_EQ(r.status, RootStatus::kConverged) << r.message;
  EXPECT_NEAR(r.root, 0.2, kXTol);
}

TEST(RootFinder, StepFunctionConvergesAtTheStep) {
  // A step has no smooth root; the safeguard (bisection) must still shrink the bracket to it.
  const double step = 0.7317;
  int calls = 0;
  const RootResult r = FindSignChange(
      [&](double x) {
        ++calls;
        return x < step ? -1.0 : 1.0;
      },
      Settings(0.0, 1.0, 0.0, 1.0));
  ASSERT_EQ(r.status, RootStatus::kConverged) << r.message;
  EXPECT_NEAR(r.root, step, 2 * kXTol);
  EXPECT_LT(r.lower, step);
  EXPECT_GE(r.upper, step);
  // Worst case of Brent is about 2–3× bisection (log2(1/1e-9) ≈ 30 steps).
  EXPECT_LE(calls, 100);
  EXPECT_EQ(calls, r.evaluations);
}

TEST(RootFinder, NoCrossingInRangeIsCensoredNotAFakeRoot) {
  const RootResult r =
      FindSignChange([](double x) { return -1.0 - x; }, Settings(1.0, 2.0, 0.0, 30.0));
  EXPECT_EQ(r.status, RootStatus::kAboveRange);
  EXPECT_FALSE(r.HasRoot());
  EXPECT_EQ(r.root, 30.0);
  EXPECT_NE(r.message.find("censored"), std::string::npos);
}

TEST(RootFinder, PositiveEverywhereIsBelowRange) {
  const RootResult r =
      FindSignChange([](double x) { return 1.0 + x; }, Settings(1.0, 2.0, 0.0, 30.0));
  EXPECT_EQ(r.status, RootStatus::kBelowRange);
  EXPECT_FALSE(r.HasRoot());
  EXPECT_EQ(r.root, 0.0);
}

TEST(RootFinder, NonFiniteValueStopsWithAStatus) {
  const RootResult r = FindSignChange(
      [](double x) { return x > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -1.0; },
      Settings(0.0, 1.0, 0.0, 1.0));
  EXPECT_EQ(r.status, RootStatus::kNonFinite);
  EXPECT_FALSE(r.HasRoot());
}

TEST(RootFinder, BudgetLeavesAValidBracket) {
  RootSettings s = Settings(0.0, 1.0, 0.0, 1.0);
  s.max_evaluations = 5;
  const RootResult r = FindSignChange([](double x) { return std::exp(x) - 1.5; }, s);
  ASSERT_EQ(r.status, RootStatus::kMaxEvaluations) << r.message;
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_LE(r.lower, std::log(1.5));
  EXPECT_GE(r.upper, std::log(1.5));
}

TEST(RootFinder, FunctionToleranceStopsEarly) {
  RootSettings s = Settings(0.0, 4.0, 0.0, 4.0);
  s.f_tolerance = 1e-3;
  const RootResult r = FindSignChange([](double x) { return x - std::sqrt(2.0); }, s);
  ASSERT_EQ(r.status, RootStatus::kConverged);
  EXPECT_LE(std::abs(r.f_root), 1e-3);
  EXPECT_NEAR(r.root, std::sqrt(2.0), 1e-3);
}

TEST(RootFinder, InvalidSettingsAreRejected) {
  EXPECT_THROW(FindSignChange([](double x) { return x; }, Settings(1.0, 0.5, 0.0, 2.0)),
               std::invalid_argument);
  RootSettings s = Settings(0.0, 1.0, 0.0, 1.0);
  s.expand_factor = 1.0;
  EXPECT_NE(s.Validate(), "");
}

}  // namespace
}  // namespace tumbledock::boundary
