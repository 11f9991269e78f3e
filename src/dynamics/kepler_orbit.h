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
  double true_anomaly = 0.0;        ///< [rad], continuous in t (not wrapped: ν(0) = ν0, +2π/rev)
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
  /// The calling thread's last 4 (elements, t) → state are remembered (thread-local, so still
  /// reentrant): a control step asks ≈ 12 times for 5 instants; the same bits either way.
  OrbitState StateAt(double t) const;

  double period() const;       ///< [s]
  double mean_motion() const;  ///< [rad/s]
  const OrbitElements& elements() const { return elements_; }

  /// Eccentric anomaly E with E − e·sin E = M, to machine precision (Newton with a safe start).
  /// M is reduced to [−π, π) first and E is returned on the same revolution as M (E = M at
  /// e = 0 and at M = kπ); requires 0 ≤ e < 1. At most kMaxKeplerIterations Newton steps.
  static double SolveKeplerEquation(double mean_anomaly, double eccentricity);
  static constexpr int kMaxKeplerIterations = 50;

  /// Position and velocity in I from orbital elements with the given true anomaly.
  static void ElementsToCartesian(const OrbitElements& elements, double true_anomaly,
                                  Vector3d* r_I, Vector3d* v_I);
  /// Orbital elements of an inertial state (used to build an independent chaser orbit in tests).
  /// Requires a bound, non-rectilinear orbit (0 ≤ e < 1). Degenerate angles: for i = 0 the node
  /// is taken on the I x axis (Ω = 0); for e = 0 the perigee is taken at the node (ω = 0).
  /// The returned true_anomaly_at_epoch is the true anomaly of (r_I, v_I), in (−π, π].
  static OrbitElements CartesianToElements(const Vector3d& r_I, const Vector3d& v_I, double mu);

  /// Perifocal → inertial rotation R_IP = Rz(Ω)·Rx(i)·Rz(ω) (columns: perigee direction,
  /// in-plane normal, orbit normal, in I).
  static Matrix3d PerifocalToInertial(const OrbitElements& elements);

 private:
  OrbitElements elements_;
  /// PerifocalToInertial(elements_), constant: formed once, not at every StateAt (its six
  /// sin/cos were a third of an orbit evaluation's libm calls; the same values bit for bit).
  Matrix3d R_IP_ = Matrix3d::Identity();
  double mean_motion_ = 0.0;
  double mean_anomaly_at_epoch_ = 0.0;
};

}  // namespace tumbledock::dynamics
