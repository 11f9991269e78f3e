#pragma once
/// Reproducible random draws for property tests: raw 53-bit draws of std::mt19937_64 mapped by
/// hand, because the standard distributions differ between standard libraries (the engine does
/// not), so a seed gives the same cases everywhere.
#include <cmath>
#include <random>

#include "core/constants.h"
#include "core/eigen_types.h"
#include "dynamics/plant.h"
#include "math/rotation.h"

namespace tumbledock::test_support {

/// Uniform in [lo, hi).
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

/// Each component uniform in [−half_width, half_width).
inline Vector3d UniformVector(std::mt19937_64& rng, double half_width) {
  return Vector3d(Uniform(rng, -half_width, half_width), Uniform(rng, -half_width, half_width),
                  Uniform(rng, -half_width, half_width));
}

/// Uniformly distributed unit quaternion (Shoemake), [q_v, q4].
inline Vector4d RandomUnitQuaternion(std::mt19937_64& rng) {
  const double u1 = Uniform(rng, 0.0, 1.0);
  const double u2 = Uniform(rng, 0.0, 2.0 * kPi);
  const double u3 = Uniform(rng, 0.0, 2.0 * kPi);
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return Vector4d(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
}

/// Random symmetric positive definite inertia with eigenvalues in [lo, hi], arbitrary axes.
inline Matrix3d RandomInertia(std::mt19937_64& rng, double lo, double hi) {
  const Matrix3d R = math::RotationFromQuaternion(RandomUnitQuaternion(rng));
  const Vector3d e(Uniform(rng, lo, hi), Uniform(rng, lo, hi), Uniform(rng, lo, hi));
  const Matrix3d I = R * e.asDiagonal() * R.transpose();
  return 0.5 * (I + I.transpose());
}

/// A random absolute plant state spanning the approach: any attitudes, rates up to 30 deg/s,
/// wheel momentum up to 1 N·m·s, 200 m and 3 m/s.
inline dynamics::PlantState RandomPlantState(std::mt19937_64& rng) {
  dynamics::PlantState s;
  s.q_DI = RandomUnitQuaternion(rng);
  s.q_CI = RandomUnitQuaternion(rng);
  s.w_DI_D = UniformVector(rng, 30.0 * kDegToRad);
  s.w_CI_C = UniformVector(rng, 30.0 * kDegToRad);
  s.h_w_C = UniformVector(rng, 0.6);
  s.r_CD_O = UniformVector(rng, 200.0);
  s.v_CD_O = UniformVector(rng, 3.0);
  return s;
}

}  // namespace tumbledock::test_support
