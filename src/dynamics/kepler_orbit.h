#pragma once
/// Keplerian orbit of the debris centre of mass and its LVLH frame O (MODEL.md).
/// O: x along the radius vector, z along the orbital angular momentum, y = z × x.
/// The frame rate is w_OI_O = [0, 0, dν/dt] and its angular acceleration [0, 0, d²ν/dt²]:
/// both vary because e ≠ 0 (dν/dt = h/r², d²ν/dt² = −2·h·ṙ/r³).
#include "core/eigen_types.h"

namespace tumbledock::dynamics {

struct OrbitElements {
  double semi_major_axis = 0.0;        ///< [m]
  double eccentricity = 0.0;           ///< [-], 0 ≤ e < 1
  double inclination = 0.0;            ///< [rad]
  double raan = 0.0;                   ///< right ascension of the ascending node [rad]
  double argument_of_perigee = 0.0;    ///< [rad]
  double true_anomaly_at_epoch = 0.0;  ///< true anomaly at t = 0 [rad]
  double mu = 0.0;                     ///< gravitational parameter [m³/s²]
};

/// The orbit and the LVLH frame at one instant.
struct OrbitState {
  Vector3d r_I = Vector3d::Zero();  ///< position in I [m]
  Vector3d v_I = Vector3d::Zero();  ///< velocity in I [m/s]
  double radius = 0.0;              ///< |r| [m]
  double radius_rate = 0.0;         ///< dr/dt [m/s]
  double true_anomaly = 0.0;        ///< [rad]
  double anomaly_rate = 0.0;        ///< dν/dt = |w_OI| [rad/s]
  double anomaly_acceleration = 0.0;  ///< d²ν/dt² [rad/s²]
  Matrix3d R_OI = Matrix3d::Identity();  ///< maps I components to O components
  Vector3d w_OI_O() const { return Vector3d(0.0, 0.0, anomaly_rate); }
  Vector3d dw_OI_O() const { return Vector3d(0.0, 0.0, anomaly_acceleration); }
};

class KeplerOrbit {
 public:
  /// Requires a > 0, 0 ≤ e < 1, mu > 0 (checked; a violation is a bug, the study checks first).
  explicit KeplerOrbit(const OrbitElements& elements);

  /// State at time t [s] after epoch: Kepler's equation solved to machine precision.
  OrbitState StateAt(double t) const;

  double period() const;       ///< [s]
  double mean_motion() const;  ///< [rad/s]
  const OrbitElements& elements() const { return elements_; }

  /// Eccentric anomaly E with E − e·sin E = M, to machine precision (Newton with a safe start).
  static double SolveKeplerEquation(double mean_anomaly, double eccentricity);

  /// Position and velocity in I from orbital elements with the given true anomaly.
  static void ElementsToCartesian(const OrbitElements& elements, double true_anomaly,
                                  Vector3d* r_I, Vector3d* v_I);
  /// Orbital elements of an inertial state (used to build an independent chaser orbit in tests).
  static OrbitElements CartesianToElements(const Vector3d& r_I, const Vector3d& v_I, double mu);

 private:
  OrbitElements elements_;
  double mean_motion_ = 0.0;
  double mean_anomaly_at_epoch_ = 0.0;
};

}  // namespace tumbledock::dynamics
