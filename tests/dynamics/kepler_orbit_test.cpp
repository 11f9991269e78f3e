// Kepler orbit against definitions independent of the implementation: the residual of Kepler's
// equation itself, the two-body integrals (energy, angular momentum vector), finite differences
// of the returned anomaly, radius, position and LVLH frame, and the element round trip.
#include "dynamics/kepler_orbit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/constants.h"
#include "support/nominal_case.h"

namespace tumbledock::dynamics {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Evaluating E − e·sin E − M in double costs ~2 ulp of max(|E|, 1): allow 4.
constexpr double kKeplerResidualUlps = 4.0;
// Two-body integrals recomputed from r, v (|r| ~ 7e6 m, |v| ~ 7.5e3 m/s): ~10 ulp of round-off.
constexpr double kIntegralRelTol = 1e-14;
// Five-point central differences f' ≈ (−f(t+2h) + 8f(t+h) − 8f(t−h) + f(t−2h))/(12h), h = 1 s:
// truncation h⁴/30·|f⁽⁵⁾| with f⁽⁵⁾ ≈ n⁵·scale (n ≈ 1.05e-3 rad/s, n⁵ ≈ 1.3e-15 s⁻⁵) is below
// round-off ≈ 1.5·ε·|f|/h, so each bound is that round-off with a ×5–10 margin.
constexpr double kFdStep = 1.0;            // [s]
constexpr double kRateFdTol = 2e-14;       // [rad/s]  ν̇: ε·|ν| (≤ 11 rad)/h ≈ 2.4e-15
constexpr double kAccelFdTol = 2e-18;      // [rad/s²] ν̈: ε·|ν̇| (1.1e-3)/h ≈ 2.4e-19
constexpr double kVelocityFdTol = 2e-8;    // [m/s]    v: ε·|r| (7.3e6 m)/h ≈ 1.6e-9
constexpr double kRadiusRateFdTol = 2e-8;  // [m/s]    ṙ: same as v
// LVLH rate from dR_OI/dt = −[w_OI_O×]·R_OI: round-off ε·|R|/h ≈ 2e-16 rad/s.
constexpr double kFrameRateFdTol = 2e-15;  // [rad/s]
// Element round trip through r, v: a few ulp amplified by the atan2/acos conditioning (e = 0.03).
constexpr double kElementAngleTol = 1e-12;  // [rad]
constexpr double kElementRelTol = 1e-12;
// Rotation-matrix identities are exact to a few ulp.
constexpr double kRoundOff = 1e-14;

TEST(KeplerEquation, ResidualAtMachinePrecisionOverGrid) {
  double worst_ulps = 0.0, worst_abs = 0.0;
  double worst_M = 0.0, worst_e = 0.0;
  constexpr int kNumM = 2001;
  for (int ie = 0; ie <= 90; ++ie) {
    const double e = 0.01 * ie;
    for (int im = 0; im < kNumM; ++im) {
      const double M = -kPi + 2.0 * kPi * im / (kNumM - 1);
      const double E = KeplerOrbit::SolveKeplerEquation(M, e);
      // The residual against the reduced M (the solver works on [−π, π)).
      const double M_reduced = M - 2.0 * kPi * std::floor((M + kPi) / (2.0 * kPi));
      const double E_reduced = E + (M_reduced - M);
      const double residual = std::abs(E_reduced - e * std::sin(E_reduced) - M_reduced);
      const double ulps = residual / (kEps * std::max(1.0, std::abs(E_reduced)));
      worst_abs = std::max(worst_abs, residual);
      if (ulps > worst_ulps) {
        worst_ulps = ulps;
        worst_M = M;
        worst_e = e;
      }
    }
  }
  std::printf(
      "[ measured ] Kepler residual: max %.2e, worst %.2f ulp of max(|E|,1) at M = %.6f, e = %.2f\n",
      worst_abs, worst_ulps, worst_M, worst_e);
  EXPECT_LE(worst_ulps, kKeplerResidualUlps) << "at M = " << worst_M << ", e = " << worst_e;
}

TEST(KeplerEquation, KeepsTheRevolutionAndExactCases) {
  for (const double e : {0.0, 0.3, 0.9}) {
    for (const double M : {-2.5, 0.4, 3.0}) {
      const double E0 = KeplerOrbit::SolveKeplerEquation(M, e);
      for (const int k : {-3, 1, 5}) {
        const double Ek = KeplerOrbit::SolveKeplerEquation(M + 2.0 * kPi * k, e);
        // Shifting M by 2πk shifts E by 2πk: round-off of |M + 2πk| ≲ 35 rad.
        EXPECT_NEAR(Ek, E0 + 2.0 * kPi * k, 64.0 * kEps * 35.0) << "e = " << e << ", M = " << M;
      }
    }
    EXPECT_EQ(KeplerOrbit::SolveKeplerEquation(0.0, e), 0.0) << "e = " << e;
  }
  EXPECT_NEAR(KeplerOrbit::SolveKeplerEquation(1.234, 0.0), 1.234, kEps * 2.0);
}

TEST(KeplerOrbit, IntegralsOfMotionAreConstant) {
  const OrbitElements el = test_support::NominalOrbit();
  const KeplerOrbit orbit(el);
  const OrbitState s0 = orbit.StateAt(0.0);
  const Vector3d h0 = s0.r_I.cross(s0.v_I);
  const double energy_exact = -el.mu / (2.0 * el.semi_major_axis);
  double worst_energy = 0.0, worst_h = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 3.0 * orbit.period() * k / 1000.0;
    const OrbitState s = orbit.StateAt(t);
    const double energy = 0.5 * s.v_I.squaredNorm() - el.mu / s.r_I.norm();
    worst_energy = std::max(worst_energy, std::abs(energy / energy_exact - 1.0));
    worst_h = std::max(worst_h, (s.r_I.cross(s.v_I) - h0).norm() / h0.norm());
    ASSERT_NEAR(s.radius, s.r_I.norm(), kIntegralRelTol * s.radius) << "t = " << t;
  }
  std::printf("[ measured ] Kepler over 3 periods: energy rel err %.2e, h vector rel err %.2e\n",
              worst_energy, worst_h);
  EXPECT_LE(worst_energy, kIntegralRelTol);
  EXPECT_LE(worst_h, kIntegralRelTol);
  // Orbit geometry: the perigee radius at ν0 = 0 and the period from Kepler's third law.
  EXPECT_NEAR(s0.radius, el.semi_major_axis * (1.0 - el.eccentricity), kRoundOff * s0.radius);
  EXPECT_NEAR(orbit.period(),
              2.0 * kPi * std::sqrt(std::pow(el.semi_major_axis, 3) / el.mu),
              kRoundOff * orbit.period());
}

// Five-point first derivative of a quantity of the orbit state.
template <class Get>
auto FivePoint(const KeplerOrbit& orbit, double t, double h, const Get& get) {
  using T = decltype(get(orbit.StateAt(t)));
  const T fp2 = get(orbit.StateAt(t + 2 * h));
  const T fp1 = get(orbit.StateAt(t + h));
  const T fm1 = get(orbit.StateAt(t - h));
  const T fm2 = get(orbit.StateAt(t - 2 * h));
  const T out = (-fp2 + 8.0 * fp1 - 8.0 * fm1 + fm2) / (12.0 * h);
  return out;
}

TEST(KeplerOrbit, RatesMatchFiniteDifferences) {
  const KeplerOrbit orbit(test_support::NominalOrbit());
  const double h = kFdStep;
  double worst_nu_dot = 0.0, worst_nu_ddot = 0.0, worst_v = 0.0, worst_rdot = 0.0,
         worst_w = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double t = 1.7 * orbit.period() * k / 200.0 + 3.3;
    const OrbitState s = orbit.StateAt(t);
    const double nu_dot = FivePoint(orbit, t, h, [](const OrbitState& o) { return o.true_anomaly; });
    const double nu_ddot =
        FivePoint(orbit, t, h, [](const OrbitState& o) { return o.anomaly_rate; });
    const Vector3d v = FivePoint(orbit, t, h, [](const OrbitState& o) -> Vector3d { return o.r_I; });
    const double r_dot = FivePoint(orbit, t, h, [](const OrbitState& o) { return o.radius; });
    const Matrix3d dR = FivePoint(orbit, t, h, [](const OrbitState& o) -> Matrix3d { return o.R_OI; });
    worst_nu_dot = std::max(worst_nu_dot, std::abs(nu_dot - s.anomaly_rate));
    worst_nu_ddot = std::max(worst_nu_ddot, std::abs(nu_ddot - s.anomaly_acceleration));
    worst_v = std::max(worst_v, (v - s.v_I).norm());
    worst_rdot = std::max(worst_rdot, std::abs(r_dot - s.radius_rate));
    // dR_OI/dt = −[w_OI_O×]·R_OI  ⇒  [w_OI_O×] = −(dR_OI/dt)·R_OIᵀ: checks that the LVLH frame
    // turns about its z axis at exactly ν̇.
    const Matrix3d W = -dR * s.R_OI.transpose();
    const Vector3d w_fd(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                        0.5 * (W(1, 0) - W(0, 1)));
    worst_w = std::max(worst_w, (w_fd - s.w_OI_O()).norm());
  }
  std::printf(
      "[ measured ] 5-point FD (h = %.1f s): nu_dot %.2e rad/s, nu_ddot %.2e rad/s2, v %.2e m/s, "
      "r_dot %.2e m/s, w_OI_O %.2e rad/s\n",
      h, worst_nu_dot, worst_nu_ddot, worst_v, worst_rdot, worst_w);
  EXPECT_LE(worst_nu_dot, kRateFdTol);
  EXPECT_LE(worst_nu_ddot, kAccelFdTol);
  EXPECT_LE(worst_v, kVelocityFdTol);
  EXPECT_LE(worst_rdot, kRadiusRateFdTol);
  EXPECT_LE(worst_w, kFrameRateFdTol);
}

TEST(KeplerOrbit, LvlhFrameIsRadialAlongTrackNormal) {
  const KeplerOrbit orbit(test_support::NominalOrbit());
  for (int k = 0; k < 50; ++k) {
    const double t = orbit.period() * k / 50.0;
    const OrbitState s = orbit.StateAt(t);
    const Matrix3d& R = s.R_OI;
    EXPECT_LT((R * R.transpose() - Matrix3d::Identity()).norm(), kRoundOff) << "t = " << t;
    EXPECT_NEAR(R.determinant(), 1.0, kRoundOff) << "t = " << t;
    const Vector3d r_O = R * s.r_I;
    const Vector3d h_O = R * s.r_I.cross(s.v_I);
    EXPECT_NEAR(r_O.x(), s.radius, kRoundOff * s.radius);
    EXPECT_LT(r_O.tail<2>().norm(), kRoundOff * s.radius) << "r_O = " << r_O.transpose();
    EXPECT_GT(h_O.z(), 0.0);
    EXPECT_LT(h_O.head<2>().norm(), kRoundOff * h_O.norm()) << "h_O = " << h_O.transpose();
    // The velocity has a positive along-track (y) component: the motion is prograde in O.
    EXPECT_GT((R * s.v_I).y(), 0.0);
  }
}

TEST(KeplerOrbit, ElementsRoundTrip) {
  OrbitElements el = test_support::NominalOrbit();
  for (const double nu : {-2.9, -1.0, 0.0, 0.5, 2.0, 3.1}) {
    Vector3d r, v;
    KeplerOrbit::ElementsToCartesian(el, nu, &r, &v);
    const OrbitElements back = KeplerOrbit::CartesianToElements(r, v, el.mu);
    EXPECT_NEAR(back.semi_major_axis, el.semi_major_axis, kElementRelTol * el.semi_major_axis);
    EXPECT_NEAR(back.eccentricity, el.eccentricity, kElementRelTol);
    EXPECT_NEAR(back.inclination, el.inclination, kElementAngleTol);
    EXPECT_NEAR(back.raan, el.raan, kElementAngleTol);
    EXPECT_NEAR(back.argument_of_perigee, el.argument_of_perigee, kElementAngleTol);
    EXPECT_NEAR(back.true_anomaly_at_epoch, nu, kElementAngleTol) << "nu = " << nu;
  }
}

TEST(KeplerOrbit, EpochTrueAnomalyIsReproduced) {
  OrbitElements el = test_support::NominalOrbit();
  el.true_anomaly_at_epoch = 2.5;
  const KeplerOrbit orbit(el);
  const OrbitState s = orbit.StateAt(0.0);
  EXPECT_NEAR(s.true_anomaly, 2.5, kElementAngleTol);
  Vector3d r, v;
  KeplerOrbit::ElementsToCartesian(el, 2.5, &r, &v);
  EXPECT_LT((s.r_I - r).norm(), kRoundOff * r.norm());
  EXPECT_LT((s.v_I - v).norm(), kRoundOff * v.norm());
  // After one period the state repeats and the continuous anomaly has advanced by 2π.
  const OrbitState s1 = orbit.StateAt(orbit.period());
  EXPECT_NEAR(s1.true_anomaly, 2.5 + 2.0 * kPi, kElementAngleTol);
  EXPECT_LT((s1.r_I - r).norm(), 1e-12 * r.norm());
}

// StateAt remembers the thread's last states by (elements, t): a remembered state must be the
// state of that orbit at that time, bit for bit, also when orbits that differ only in one element
// ask for the same instants in turn and more instants than it remembers are asked for.
// (The eccentricities differ by 1e-9 so that the two orbits' states differ at every t.)
TEST(KeplerOrbit, RememberedStatesAreThoseOfTheAskingOrbit) {
  const OrbitElements base = test_support::NominalOrbit();
  OrbitElements other = base;
  other.eccentricity = base.eccentricity + 1e-9;
  const KeplerOrbit a(base);
  const KeplerOrbit b(other);
  const double times[] = {0.0, 0.025, 0.05, 0.1, 0.05, 0.0, 1e4, 0.025};
  // The reference: each state computed right after evicting every remembered one.
  const auto fresh = [](const KeplerOrbit& orbit, double t) {
    const KeplerOrbit evict(test_support::NominalOrbit());
    for (int i = 0; i < 8; ++i) evict.StateAt(-1.0 - i);
    return orbit.StateAt(t);
  };
  const auto same = [](const OrbitState& x, const OrbitState& y) {
    return x.r_I == y.r_I && x.v_I == y.v_I && x.R_OI == y.R_OI && x.radius == y.radius &&
           x.radius_rate == y.radius_rate && x.true_anomaly == y.true_anomaly &&
           x.anomaly_rate == y.anomaly_rate && x.anomaly_acceleration == y.anomaly_acceleration;
  };
  for (const double t : times) {
    const OrbitState from_a = a.StateAt(t);
    const OrbitState from_b = b.StateAt(t);
    EXPECT_TRUE(same(from_a, a.StateAt(t))) << "t = " << t;
    EXPECT_TRUE(same(from_a, fresh(a, t))) << "t = " << t;
    EXPECT_TRUE(same(from_b, fresh(b, t))) << "t = " << t;
    EXPECT_FALSE(same(from_a, from_b)) << "t = " << t;
  }
}

}  // namespace
}  // namespace tumbledock::dynamics
