#pragma once
/// Deterministic random CARE instances shaped like the SDRE docking problem (12 states, 6
/// inputs), for tests and benchmarks. Riccati code knows nothing of spacecraft; only these
/// generators borrow the shape:
///   x = [q_v (3), ω (3), r (3), v (3)],  u = [τ (3), F (3)],
///   A = [ A_qq  ½(q₄I + [q_v×])   0       0     ]   kinematics
///       [ A_ωq  −J⁻¹[ω×]J         0       0     ]   gyroscopic (SDC), gravity-gradient-like
///       [ 0     0                 0       I     ]   translation kinematics
///       [ A_vq  A_vω              A_vr    A_vv  ]   Clohessy–Wiltshire (n_o) + coupling
///   B = [ 0       0   ]
///       [ −J⁻¹    0   ]
///       [ 0       0   ]
///       [ C_vτ    I/m ]   (C_vτ: wheel-torque → grip-point coupling, optional)
///   Q = I₁₂, R = diag(r̃·I₃, r_F·I₃).
/// Magnitudes follow ../shared/MODEL.md: chaser mass ≈ 50 kg, inertia ≈ 2.2 kg·m², debris
/// spin up to ≈ 20 deg/s, grip point ≈ 1.4 m from the centre of mass; r̃ ∈ [100, 300].
/// Random numbers: SplitMix64 and our own uniform mapping, so instances are identical on
/// every standard library.
#include <cmath>
#include <cstdint>

#include <Eigen/Dense>

namespace tumbledock::riccati::testing {

using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12x6d = Eigen::Matrix<double, 12, 6>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct CareInstance {
  Matrix12d A = Matrix12d::Zero();
  Matrix12x6d B = Matrix12x6d::Zero();
  Matrix12d Q = Matrix12d::Identity();
  Matrix6d R = Matrix6d::Identity();
};

/// SplitMix64 (Steele, Lea, Flood 2014): small, fast, identical everywhere.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    const double u = static_cast<double>(Next() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

 private:
  std::uint64_t state_;
};

inline Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

inline Eigen::Matrix3d RandomMatrix3(SplitMix64& rng, double amplitude) {
  Eigen::Matrix3d X;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) X(i, j) = rng.Uniform(-amplitude, amplitude);
  }
  return X;
}

inline Eigen::Vector3d RandomVector3(SplitMix64& rng, double amplitude) {
  return Eigen::Vector3d(rng.Uniform(-amplitude, amplitude), rng.Uniform(-amplitude, amplitude),
                         rng.Uniform(-amplitude, amplitude));
}

/// Orbital rate of the generated instances [rad/s] (≈ 700 km LEO).
inline constexpr double kOrbitRate = 1.1e-3;

/// A tumbling, off-equilibrium SDRE-shaped instance (index selects the random stream).
/// r_F is drawn from [r_force_min, r_force_max]; the default range keeps ‖P‖ ≲ 2e3 so that
/// a relative residual ‖R(P)‖/‖Q‖ ≤ 1e-12 is attainable in double precision (it scales
/// with ε·‖G‖·‖P‖²/‖Q‖; the project's R_F = 100 gives ‖P‖ ≈ 1e4–1e5).
inline CareInstance MakeSdreInstance(std::uint64_t seed, int index, double r_force_min = 0.2,
                                     double r_force_max = 2.0) {
  SplitMix64 rng(seed * 0x100000001B3ull + static_cast<std::uint64_t>(index));
  CareInstance c;
  const Eigen::Vector3d inertia(rng.Uniform(1.5, 3.5), rng.Uniform(1.5, 3.5),
                                rng.Uniform(1.5, 3.5));  // [kg m²]
  const Eigen::Matrix3d J = inertia.asDiagonal();
  const Eigen::Matrix3d J_inv = inertia.cwiseInverse().asDiagonal();
  const double mass = rng.Uniform(40.0, 70.0);  // [kg]
  const Eigen::Vector3d q_v = RandomVector3(rng, 0.5);
  const double q4 = std::sqrt(std::max(0.0, 1.0 - q_v.squaredNorm()));
  const Eigen::Vector3d w = RandomVector3(rng, 0.4);  // [rad/s]
  const double n2 = kOrbitRate * kOrbitRate;

  c.A.block<3, 3>(0, 0) = RandomMatrix3(rng, 0.02);
  c.A.block<3, 3>(0, 3) = 0.5 * (q4 * Eigen::Matrix3d::Identity() + Skew(q_v));
  c.A.block<3, 3>(3, 0) = 3.0 * n2 * RandomMatrix3(rng, 1.0);
  c.A.block<3, 3>(3, 3) = -J_inv * Skew(w) * J;
  c.A.block<3, 3>(6, 9) = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d A_vr = Eigen::Matrix3d::Zero();
  A_vr(0, 0) = 3.0 * n2;
  A_vr(2, 2) = -n2;
  c.A.block<3, 3>(9, 6) = A_vr + n2 * RandomMatrix3(rng, 0.5);
  Eigen::Matrix3d A_vv = Eigen::Matrix3d::Zero();
  A_vv(0, 1) = 2.0 * kOrbitRate;
  A_vv(1, 0) = -2.0 * kOrbitRate;
  c.A.block<3, 3>(9, 9) = A_vv;
  c.A.block<3, 3>(9, 0) = RandomMatrix3(rng, 0.01);
  c.A.block<3, 3>(9, 3) = RandomMatrix3(rng, 0.05);

  c.B.block<3, 3>(3, 0) = -J_inv;
  const Eigen::Vector3d grip_point = RandomVector3(rng, 1.0);  // [m] from the centre of mass
  c.B.block<3, 3>(9, 0) = -Skew(grip_point) * J_inv + RandomMatrix3(rng, 0.05) * J_inv;
  c.B.block<3, 3>(9, 3) = Eigen::Matrix3d::Identity() / mass;

  const double r_torque = rng.Uniform(100.0, 300.0);
  const double r_force = rng.Uniform(r_force_min, r_force_max);
  c.R.diagonal() << r_torque, r_torque, r_torque, r_force, r_force, r_force;
  return c;
}

/// Near the equilibrium x → 0 with isotropic inertia: A is (up to `perturbation`) the
/// exact double-integrator structure (attitude ½·I kinematics, translation with or without
/// the Clohessy–Wiltshire terms), so the Hamiltonian has repeated eigenvalues. With
/// `coupled` false the problem is exactly block-diagonal (attitude | translation).
inline CareInstance MakeNearEquilibriumInstance(std::uint64_t seed, int index,
                                                double perturbation, bool coupled,
                                                bool orbital_terms) {
  SplitMix64 rng(seed * 0x100000001B3ull + static_cast<std::uint64_t>(index) + 7777);
  CareInstance c;
  const double inertia = rng.Uniform(1.5, 3.5);  // [kg m²], isotropic
  const double mass = rng.Uniform(40.0, 70.0);    // [kg]
  const double n2 = kOrbitRate * kOrbitRate;
  c.A.block<3, 3>(0, 3) = 0.5 * Eigen::Matrix3d::Identity();
  c.A.block<3, 3>(6, 9) = Eigen::Matrix3d::Identity();
  if (orbital_terms) {
    c.A(9, 6) = 3.0 * n2;
    c.A(11, 8) = -n2;
    c.A(9, 10) = 2.0 * kOrbitRate;
    c.A(10, 9) = -2.0 * kOrbitRate;
  }
  if (perturbation > 0.0) {
    c.A.block<3, 3>(3, 3) += RandomMatrix3(rng, perturbation);
    c.A.block<3, 3>(0, 0) += RandomMatrix3(rng, perturbation);
    if (coupled) c.A.block<3, 3>(9, 3) += RandomMatrix3(rng, perturbation);
  }
  c.B.block<3, 3>(3, 0) = -Eigen::Matrix3d::Identity() / inertia;
  c.B.block<3, 3>(9, 3) = Eigen::Matrix3d::Identity() / mass;
  if (coupled) c.B.block<3, 3>(9, 0) = -Skew(RandomVector3(rng, 1.0)) / inertia;
  const double r_torque = rng.Uniform(100.0, 300.0);
  const double r_force = rng.Uniform(0.2, 2.0);
  c.R.diagonal() << r_torque, r_torque, r_torque, r_force, r_force, r_force;
  return c;
}

}  // namespace tumbledock::riccati::testing
