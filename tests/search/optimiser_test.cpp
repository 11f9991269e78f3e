// The NLopt wrapper on analytic objectives whose maxima are known in closed form, through the
// same interface the worst-case search uses: the maximum found, the NaN guard, the exception
// message, the stop request and determinism for 1 and 2 threads.
#include "search/optimiser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tumbledock::search {
namespace {

// f(x) = 3 − Σ (x_i − c_i)²: maximum 3 at c (inside the box).
const std::vector<double> kCentre = {0.3, -0.7, 1.2};
ObjectiveValue Paraboloid(const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - kCentre[i]) * (x[i] - kCentre[i]);
  ObjectiveValue v;
  v.value = 3.0 - s;
  return v;
}

Box Cube(double half, int n) {
  Box b;
  b.lower.assign(n, -half);
  b.upper.assign(n, half);
  return b;
}

OptimiseOptions Options(const std::string& global, long budget) {
  OptimiseOptions o;
  o.settings.algorithm = global;
  o.settings.local_algorithm = "BOBYQA";
  o.settings.max_evaluations = budget;
  o.settings.local_evaluations = 60;
  o.settings.local_starts = 2;
  o.settings.xtol_rel = 1e-8;
  o.settings.ftol_rel = 1e-12;
  o.seed = 42;
  return o;
}

TEST(Optimiser, GlobalPlusPolishFindsTheParaboloidMaximum) {
  for (const char* algorithm : {"DIRECT_L", "CRS2", "ISRES", "MLSL"}) {
    const OptimiseResult r = Optimise(Paraboloid, Cube(2.0, 3), Options(algorithm, 150));
    // A smooth quadratic: BOBYQA's model is exact, so the polish lands on c to ~1e-6 in x,
    // i.e. f within 1e-9 of its maximum.
    EXPECT_NEAR(r.value, 3.0, 1e-6) << algorithm << ": " << r.stop_reason;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.x[i], kCentre[i], 1e-3) << algorithm;
    EXPECT_EQ(r.evaluations, static_cast<long>(r.history.size()));
    EXPECT_FALSE(r.stop_reason.empty());
  }
}

// Two peaks: a broad low one at −1 (height 1) and a narrow high one at +1.5 (height 2). A local
// search from the box centre climbs the low one; the global phase must find the high one.
ObjectiveValue TwoPeaks(const std::vector<double>& x) {
  const double low = std::exp(-(x[0] + 1.0) * (x[0] + 1.0) - (x[1] + 1.0) * (x[1] + 1.0));
  const double high = 2.0 * std::exp(-8.0 * ((x[0] - 1.5) * (x[0] - 1.5) + (x[1] - 1.5) * (x[1] - 1.5)));
  ObjectiveValue v;
  v.value = low + high;
  return v;
}

TEST(Optimiser, GlobalPhaseFindsTheHigherOfTwoPeaks) {
  const OptimiseResult r = Optimise(TwoPeaks, Cube(2.0, 2), Options("DIRECT_L", 200));
  EXPECT_NEAR(r.value, 2.0, 1e-4);  // the low peak adds e^{-12.5}·... ≈ 4e-6 at (1.5, 1.5)
  EXPECT_NEAR(r.x[0], 1.5, 1e-2);
  EXPECT_NEAR(r.x[1], 1.5, 1e-2);
  // The random comparison has the same budget and does not do better than the search.
  ASSERT_EQ(static_cast<long>(r.random.size()), r.evaluations);
  EXPECT_GE(r.value, r.random_best_value);
}

TEST(Optimiser, NonFiniteValuesNeverReachNlopt) {
  // NaN on half the box: each such evaluation gets the failure value and is marked failed.
  const Objective f = [](const std::vector<double>& x) {
    ObjectiveValue v = Paraboloid(x);
    if (x[0] > 0.5) v.value = std::numeric_limits<double>::quiet_NaN();
    return v;
  };
  OptimiseOptions o = Options("DIRECT_L", 100);
  o.failure_value = -100.0;
  const OptimiseResult r = Optimise(f, Cube(2.0, 3), o);
  long failed = 0;
  for (const Evaluation& e : r.history) {
    EXPECT_TRUE(std::isfinite(e.value));
    if (e.x[0] > 0.5) {
      EXPECT_TRUE(e.failed);
      EXPECT_EQ(e.value, -100.0);
      ++failed;
    }
  }
  EXPECT_GT(failed, 0);
  EXPECT_EQ(r.failed, failed);
  EXPECT_NEAR(r.value, 3.0, 1e-6);  // the maximum (x0 = 0.3) lies in the finite half
}

TEST(Optimiser, ExceptionInTheObjectiveReachesTheCallerWithItsMessage) {
  const Objective f = [](const std::vector<double>& x) -> ObjectiveValue {
    if (x[1] > 1.0) throw std::runtime_error("inertia out of range at this point");
    return Paraboloid(x);
  };
  try {
    Optimise(f, Cube(2.0, 3), Options("DIRECT_L", 100));
    FAIL() << "expected the objective's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "inertia out of range at this point");
  }
}

TEST(Optimiser, StopRequestEndsTheSearch) {
  const Objective f = [](const std::vector<double>& x) {
    ObjectiveValue v = Paraboloid(x);
    if (v.value > 2.0) {
      v.stop = true;
      v.detail["stop_message"] = "good enough";
    }
    return v;
  };
  const OptimiseResult r = Optimise(f, Cube(2.0, 3), Options("DIRECT_L", 500));
  EXPECT_GT(r.history.back().value, 2.0);
  EXPECT_LT(r.evaluations, 500);
  EXPECT_NE(r.stop_reason.find("good enough"), std::string::npos) << r.stop_reason;
}

TEST(Optimiser, SameSeedSameHistoryForOneAndTwoThreads) {
  for (const char* algorithm : {"CRS2", "DIRECT_L"}) {
    OptimiseOptions o = Options(algorithm, 80);
    o.threads = 1;
    const OptimiseResult a = Optimise(TwoPeaks, Cube(2.0, 2), o);
    o.threads = 2;
    const OptimiseResult b = Optimise(TwoPeaks, Cube(2.0, 2), o);
    ASSERT_EQ(a.history.size(), b.history.size()) << algorithm;
    for (std::size_t i = 0; i < a.history.size(); ++i) {
      EXPECT_EQ(a.history[i].x, b.history[i].x) << algorithm << " evaluation " << i;
    }
    ASSERT_EQ(a.random.size(), b.random.size());
    for (std::size_t i = 0; i < a.random.size(); ++i) EXPECT_EQ(a.random[i].x, b.random[i].x);
    EXPECT_EQ(a.x, b.x);
  }
}

TEST(Optimiser, BadBoxAndUnknownAlgorithmAreRejected) {
  Box b = Cube(1.0, 2);
  b.lower[1] = 2.0;
  EXPECT_THROW(Optimise(Paraboloid, b, Options("DIRECT_L", 10)), std::invalid_argument);
  EXPECT_THROW(Optimise(Paraboloid, Cube(1.0, 2), Options("SIMPLEX", 10)), std::invalid_argument);
}

// Screening alone (no global algorithm) and polishes from its best: the maximum of the paraboloid,
// every screening point inside the box, and the screening points differ with the seed.
TEST(Optimiser, ScreeningThenPolishFindsTheMaximumAndDependsOnTheSeed) {
  OptimiseOptions o = Options("DIRECT_L", 0);
  o.settings.screening = 32;
  const OptimiseResult r = Optimise(Paraboloid, Cube(2.0, 3), o);
  EXPECT_NEAR(r.value, 3.0, 1e-6) << r.stop_reason;
  long screening = 0;
  for (const Evaluation& e : r.history) {
    if (e.phase != Phase::kScreening) continue;
    ++screening;
    for (double xi : e.x) {
      EXPECT_GE(xi, -2.0);
      EXPECT_LE(xi, 2.0);
    }
  }
  EXPECT_EQ(screening, 32);
  o.seed = 43;
  const OptimiseResult other = Optimise(Paraboloid, Cube(2.0, 3), o);
  EXPECT_NE(other.history.front().x, r.history.front().x);
}

// A stop request in the screening phase keeps exactly the points up to the first one asking
// (in index order), whatever the thread count; nothing runs after it.
TEST(Optimiser, ScreeningStopsAtTheFirstRequestForAnyThreadCount) {
  const Objective stop_high = [](const std::vector<double>& x) {
    ObjectiveValue v = Paraboloid(x);
    v.stop = v.value > 0.0;
    if (v.stop) v.detail["stop_message"] = "high";
    return v;
  };
  std::vector<std::vector<double>> seen;
  for (int threads : {1, 3}) {
    OptimiseOptions o = Options("DIRECT_L", 50);
    o.settings.screening = 64;
    o.threads = threads;
    const OptimiseResult r = Optimise(stop_high, Cube(2.0, 3), o);
    ASSERT_FALSE(r.history.empty());
    for (const Evaluation& e : r.history) EXPECT_EQ(e.phase, Phase::kScreening);
    EXPECT_GT(r.history.back().value, 0.0);
    for (std::size_t k = 0; k + 1 < r.history.size(); ++k) EXPECT_LE(r.history[k].value, 0.0);
    std::vector<double> xs;
    for (const Evaluation& e : r.history) xs.insert(xs.end(), e.x.begin(), e.x.end());
    seen.push_back(xs);
  }
  EXPECT_EQ(seen[0], seen[1]);
}

}  // namespace
}  // namespace tumbledock::search

namespace tumbledock::search {
namespace {

/// A maximum on a set of measure zero: f(x, y) = exp(−(x − 0.6)²)·max(0, 1 − |y − 0.37|/0.002) on
/// [−1, 1]² is 1 at (0.6, 0.37) and exactly 0 once |y − 0.37| ≥ 0.002: no sample of 16 points
/// lands there, and a polish of f from them sees a flat function. The projection (x, y) ↦ (x, 0.37) — what the worst-case search knows
/// about principal-axis spins — puts the best points on the ridge, and the polish of f∘projection
/// climbs along it.
TEST(Optimiser, ProjectionsFindAMaximumOnASetOfMeasureZero) {
  const Objective ridge = [](const std::vector<double>& x) {
    ObjectiveValue v;
    const double y = std::abs(x[1] - 0.37) / 0.002;
    v.value = std::exp(-(x[0] - 0.6) * (x[0] - 0.6)) * std::max(0.0, 1.0 - y);
    return v;
  };
  OptimiseOptions o = Options("DIRECT_L", 0);
  o.settings.screening = 16;
  o.settings.local_evaluations = 30;
  const OptimiseResult without = Optimise(ridge, Cube(1.0, 2), o);
  EXPECT_LT(without.value, 0.01);
  o.projections = {[](const std::vector<double>& x) -> std::optional<std::vector<double>> {
    return std::vector<double>{x[0], 0.37};
  }};
  const OptimiseResult with = Optimise(ridge, Cube(1.0, 2), o);
  EXPECT_GT(with.value, 0.999);
  EXPECT_NEAR(with.x[0], 0.6, 0.05);
  long derived = 0;
  for (const Evaluation& e : with.history) {
    if (e.phase != Phase::kDerived) continue;
    ++derived;
    EXPECT_EQ(e.x[1], 0.37);  // the history holds the points evaluated: on the ridge
  }
  EXPECT_GE(derived, 16 + 1);  // the projected sample and the polish along the ridge
  EXPECT_NE(with.stop_reason.find("derived polish"), std::string::npos) << with.stop_reason;
}

}  // namespace
}  // namespace tumbledock::search
