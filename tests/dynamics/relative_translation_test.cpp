// Uncontrolled relative motion against an independent oracle: two Kepler orbits (debris and
// chaser, each propagated analytically in I) differenced and rotated into the debris' LVLH frame.
// The integrated model (RelativeAcceleration_O alone, and the full Plant) must follow it over one
// orbital period. The same oracle measures RK4's observed order of convergence.
#include "dynamics/relative_translation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "dynamics/kepler_orbit.h"
#include "dynamics/plant.h"
#include "math/rk4.h"
#include "support/nominal_case.h"
#include "support/tolerances.h"

namespace tumbledock::dynamics {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using test_support::kRk4OrderHigh;
using test_support::kRk4OrderLow;

// MODEL.md's requirement for the uncontrolled relative motion over one orbit.
constexpr double kPositionTol = 1e-3;  // [m]

struct Oracle {
  KeplerOrbit debris;
  KeplerOrbit chaser;
};

// Builds the chaser's own orbit from the debris orbit and the relative state in O at t = 0:
// r_C = r_D + R_IO·r,  v_C = v_D + R_IO·(v + Ω×r).
Oracle MakeOracle(const OrbitElements& debris_elements, const Vector3d& r0_O,
                  const Vector3d& v0_O) {
  const KeplerOrbit debris(debris_elements);
  const OrbitState s = debris.StateAt(0.0);
  const Matrix3d R_IO = s.R_OI.transpose();
  const Vector3d r_C = s.r_I + R_IO * r0_O;
  const Vector3d v_C = s.v_I + R_IO * (v0_O + s.w_OI_O().cross(r0_O));
  return Oracle{debris, KeplerOrbit(KeplerOrbit::CartesianToElements(r_C, v_C, debris_elements.mu))};
}

// Relative position and velocity (rate of O components) of the two analytic orbits at t.
void OracleRelative(const Oracle& o, double t, Vector3d* r_O, Vector3d* v_O) {
  const OrbitState d = o.debris.StateAt(t);
  const OrbitState c = o.chaser.StateAt(t);
  *r_O = d.R_OI * (c.r_I - d.r_I);
  *v_O = d.R_OI * (c.v_I - d.v_I) - d.w_OI_O().cross(*r_O);
}

const Vector3d kR0_O(50.0, 27.0, 100.0);  // [m] MODEL.md initial relative position
const Vector3d kV0_O(0.0, -2.0, 0.0);     // [m/s] MODEL.md initial relative velocity

struct RunError {
  double max_position = 0.0;  // [m] over the output samples
  double max_velocity = 0.0;  // [m/s]
  double final_position = 0.0;
};

// Integrates RelativeAcceleration_O with RK4 (step h) from 0 to t_end, comparing with the oracle
// every `output_every` steps.
RunError IntegrateRelative(const Oracle& o, double h, int steps, int output_every) {
  const double mu = o.debris.elements().mu;
  const auto f = [&](double t, const Vector6& x) -> Vector6 {
    const OrbitState s = o.debris.StateAt(t);
    Vector6 dx;
    dx.head<3>() = x.tail<3>();
    dx.tail<3>() = RelativeAcceleration_O(s, x.head<3>(), x.tail<3>(), Vector3d::Zero(), 1.0, mu);
    return dx;
  };
  Vector6 x;
  x << kR0_O, kV0_O;
  RunError err;
  for (int k = 1; k <= steps; ++k) {
    x = math::Rk4Step(f, (k - 1) * h, x, h);
    if (k % output_every == 0 || k == steps) {
      Vector3d r, v;
      OracleRelative(o, k * h, &r, &v);
      const double e = (x.head<3>() - r).norm();
      err.max_position = std::max(err.max_position, e);
      err.max_velocity = std::max(err.max_velocity, (x.tail<3>() - v).norm());
      err.final_position = e;
    }
  }
  return err;
}

TEST(RelativeTranslation, OracleReproducesInitialState) {
  const Oracle o = MakeOracle(test_support::NominalOrbit(), kR0_O, kV0_O);
  Vector3d r, v;
  OracleRelative(o, 0.0, &r, &v);
  // Differencing two 7e6 m positions: round-off ≈ ε·7e6 m ≈ 2e-9 m; velocities ≈ 2e-12 m/s.
  EXPECT_LT((r - kR0_O).norm(), 1e-7) << r.transpose();
  EXPECT_LT((v - kV0_O).norm(), 1e-9) << v.transpose();
}

TEST(RelativeTranslation, MatchesTwoKeplerOrbitsOverOnePeriod) {
  const Oracle o = MakeOracle(test_support::NominalOrbit(), kR0_O, kV0_O);
  const double period = o.debris.period();
  for (const double h : {1.0, 10.0}) {
    const int steps = static_cast<int>(std::ceil(period / h));
    const int output_every = std::max(1, static_cast<int>(std::lround(10.0 / h)));
    const RunError err = IntegrateRelative(o, h, steps, output_every);
    std::printf(
        "[ measured ] relative motion vs two Kepler orbits, RK4 h = %.0f s, output 10 s, "
        "%.0f s (period %.1f s): max |dr| = %.3e m, max |dv| = %.3e m/s\n",
        h, steps * h, period, err.max_position, err.max_velocity);
    EXPECT_LT(err.max_position, kPositionTol) << "h = " << h;
  }
}

TEST(RelativeTranslation, MatchesTwoKeplerOrbitsOnAnEccentricOrbit) {
  // e = 0.3 (perigee 7000 km, apogee 13000 km): the orbital rate varies 3.4× around the orbit, so
  // every ν̇, ν̈ term of the exact relative dynamics is exercised; the same 1 mm over a period.
  OrbitElements elements = test_support::NominalOrbit();
  elements.semi_major_axis = 1.0e7;
  elements.eccentricity = 0.3;
  const Oracle o = MakeOracle(elements, kR0_O, kV0_O);
  const double h = 1.0;
  const int steps = static_cast<int>(std::ceil(o.debris.period() / h));
  const RunError err = IntegrateRelative(o, h, steps, 10);
  std::printf("[ measured ] e = 0.3: relative motion vs two Kepler orbits, RK4 h = 1 s, %d s: "
              "max |dr| = %.3e m\n", steps, err.max_position);
  EXPECT_LT(err.max_position, kPositionTol);
}

TEST(RelativeTranslation, PlantMatchesTwoKeplerOrbits) {
  // The full plant with no command: its translational block must be the same nonlinear motion
  // (the attitude blocks evolve too, but without thrust they do not couple into translation).
  const PlantModel model = test_support::PlantModelWithoutMisalignment();
  const Plant plant(model);
  const Oracle o = MakeOracle(model.orbit, kR0_O, kV0_O);
  PlantState s0;
  s0.w_DI_D = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  s0.r_CD_O = kR0_O;
  s0.v_CD_O = kV0_O;
  const ActuatorCommand none;
  const auto f = [&](double t, const PlantVector& x) -> PlantVector {
    return plant.Derivative(t, x, none);
  };
  constexpr double kStep = 1.0;  // [s]
  const int steps = static_cast<int>(std::ceil(o.debris.period() / kStep));
  PlantVector x = s0.Pack();
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    x = math::Rk4Step(f, (k - 1) * kStep, x, kStep);
    if (k % 10 == 0) {
      Vector3d r, v;
      OracleRelative(o, k * kStep, &r, &v);
      worst = std::max(worst, (PlantState::Unpack(x).r_CD_O - r).norm());
    }
  }
  std::printf("[ measured ] Plant (RK4 h = %.0f s, output 10 s, %d s) vs Kepler: max |dr| = %.3e m\n",
              kStep, steps, worst);
  EXPECT_LT(worst, kPositionTol);
}

TEST(RelativeTranslation, Rk4ObservedOrderIsFour) {
  // Final-position error after one period at h, h/2, h/4 against the analytic oracle. The steps
  // are large enough that the error is far above the oracle's round-off (≈1e-8 m).
  const Oracle o = MakeOracle(test_support::NominalOrbit(), kR0_O, kV0_O);
  const double period = o.debris.period();
  double errors[3];
  const int base_steps = 40;  // h ≈ 150 s
  for (int i = 0; i < 3; ++i) {
    const int steps = base_steps << i;
    errors[i] = IntegrateRelative(o, period / steps, steps, steps).final_position;
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::printf(
      "[ measured ] RK4 order on relative orbit: h = %.1f/%.1f/%.1f s, errors %.3e/%.3e/%.3e m, "
      "orders %.3f, %.3f\n",
      period / base_steps, period / (2 * base_steps), period / (4 * base_steps), errors[0],
      errors[1], errors[2], order1, order2);
  EXPECT_GE(order2, kRk4OrderLow);
  EXPECT_LE(order2, kRk4OrderHigh);
  EXPECT_GE(order1, kRk4OrderLow);
  EXPECT_LE(order1, kRk4OrderHigh);
}

TEST(RelativeTranslation, ThrustAddsForceOverMass) {
  const KeplerOrbit orbit(test_support::NominalOrbit());
  const OrbitState s = orbit.StateAt(123.0);
  const Vector3d r(3.0, -4.0, 5.0), v(0.1, 0.2, -0.3), F(1.0, -2.0, 0.5);
  const double m = 50.0;
  const Vector3d a0 = RelativeAcceleration_O(s, r, v, Vector3d::Zero(), m, orbit.elements().mu);
  const Vector3d a1 = RelativeAcceleration_O(s, r, v, F, m, orbit.elements().mu);
  // Accelerations ~1e-5 m/s²: exact to round-off of the sum.
  EXPECT_LT((a1 - a0 - F / m).norm(), 1e-15) << (a1 - a0).transpose();
}

TEST(RelativeTranslation, DifferentialGravityMatchesDirectFormula) {
  // At 1 km separation the direct difference μR/|R|³ − μρ/|ρ|³ keeps ~10 significant digits;
  // the cancellation-free form used by the implementation must agree to that level.
  const KeplerOrbit orbit(test_support::NominalOrbit());
  const OrbitState s = orbit.StateAt(0.0);
  const double mu = orbit.elements().mu;
  const Vector3d r(700.0, -500.0, 400.0);
  const Vector3d R(s.radius, 0.0, 0.0);
  const Vector3d rho = R + r;
  const Vector3d direct = mu * R / std::pow(R.norm(), 3) - mu * rho / std::pow(rho.norm(), 3);
  const Vector3d W = s.w_OI_O(), dW = s.dw_OI_O();
  const Vector3d kinematic = -dW.cross(r) - W.cross(W.cross(r));
  const Vector3d a = RelativeAcceleration_O(s, r, Vector3d::Zero(), Vector3d::Zero(), 1.0, mu);
  constexpr double kDirectRoundOff = 1e-13;  // [m/s²] ε·|g| (8 m/s²)·few: the direct form's noise
  EXPECT_LT((a - kinematic - direct).norm(), kDirectRoundOff)
      << "implemented " << (a - kinematic).transpose() << ", direct " << direct.transpose();
}

}  // namespace
}  // namespace tumbledock::dynamics
