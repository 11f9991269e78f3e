#include "dynamics/kepler_orbit.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>

#include "core/constants.h"
#include "core/error.h"

namespace tumbledock::dynamics {
namespace {

// Reduces an angle to [−π, π); returns the number of whole turns removed.
double ReduceAngle(double angle, double* turns) {
  const double k = std::floor((angle + kPi) / kTwoPi);
  *turns = k;
  return angle - kTwoPi * k;
}

// E from ν on the same revolution (ν in (−π, π] → E in (−π, π]).
double EccentricFromTrue(double nu, double e) {
  return 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * nu),
                          std::sqrt(1.0 + e) * std::cos(0.5 * nu));
}

double TrueFromEccentric(double E, double e) {
  return 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(0.5 * E),
                          std::sqrt(1.0 - e) * std::cos(0.5 * E));
}

}  // namespace

KeplerOrbit::KeplerOrbit(const OrbitElements& elements) : elements_(elements) {
  TUMBLEDOCK_CHECK(elements.semi_major_axis > 0.0,
                   "semi_major_axis = " + std::to_string(elements.semi_major_axis));
  TUMBLEDOCK_CHECK(elements.eccentricity >= 0.0 && elements.eccentricity < 1.0,
                   "eccentricity = " + std::to_string(elements.eccentricity));
  TUMBLEDOCK_CHECK(elements.mu > 0.0, "mu = " + std::to_string(elements.mu));
  const double a = elements.semi_major_axis;
  const double e = elements.eccentricity;
  R_IP_ = PerifocalToInertial(elements_);
  mean_motion_ = std::sqrt(elements.mu / (a * a * a));
  double turns = 0.0;
  const double nu0 = ReduceAngle(elements.true_anomaly_at_epoch, &turns);
  const double E0 = EccentricFromTrue(nu0, e);
  mean_anomaly_at_epoch_ = E0 - e * std::sin(E0) + kTwoPi * turns;
}

double KeplerOrbit::period() const { return kTwoPi / mean_motion_; }
double KeplerOrbit::mean_motion() const { return mean_motion_; }

double KeplerOrbit::SolveKeplerEquation(double mean_anomaly, double eccentricity) {
  const double e = eccentricity;
  double turns = 0.0;
  const double M = ReduceAngle(mean_anomaly, &turns);
  // Danby's start E0 = M + 0.85·e·sign(sin M) lies on the correct side of the root for every
  // M in [−π, π) and 0 ≤ e < 1, so Newton converges monotonically after at most one step.
  const double s = std::sin(M);
  double E = M + 0.85 * e * (s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0));
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  for (int i = 0; i < kMaxKeplerIterations; ++i) {
    const double f = E - e * std::sin(E) - M;
    const double fp = 1.0 - e * std::cos(E);
    const double dE = f / fp;
    E -= dE;
    // Quadratic convergence: once the step is at round-off the iterate is at machine precision.
    if (std::abs(dE) <= 4.0 * kEps * (1.0 + std::abs(E))) break;
  }
  return E + kTwoPi * turns;
}

Matrix3d KeplerOrbit::PerifocalToInertial(const OrbitElements& el) {
  const double cO = std::cos(el.raan), sO = std::sin(el.raan);
  const double ci = std::cos(el.inclination), si = std::sin(el.inclination);
  const double cw = std::cos(el.argument_of_perigee), sw = std::sin(el.argument_of_perigee);
  Matrix3d Rz_raan, Rx_inc, Rz_argp;
  Rz_raan << cO, -sO, 0.0, sO, cO, 0.0, 0.0, 0.0, 1.0;
  Rx_inc << 1.0, 0.0, 0.0, 0.0, ci, -si, 0.0, si, ci;
  Rz_argp << cw, -sw, 0.0, sw, cw, 0.0, 0.0, 0.0, 1.0;
  return Rz_raan * Rx_inc * Rz_argp;
}

void KeplerOrbit::ElementsToCartesian(const OrbitElements& el, double true_anomaly, Vector3d* r_I,
                                      Vector3d* v_I) {
  const double e = el.eccentricity;
  const double p = el.semi_major_axis * (1.0 - e * e);
  const double cn = std::cos(true_anomaly), sn = std::sin(true_anomaly);
  const double r = p / (1.0 + e * cn);
  const double vscale = std::sqrt(el.mu / p);
  const Matrix3d R_IP = PerifocalToInertial(el);
  *r_I = R_IP * Vector3d(r * cn, r * sn, 0.0);
  *v_I = R_IP * Vector3d(-vscale * sn, vscale * (e + cn), 0.0);
}

namespace {

// The calling thread's last orbit states (KeplerOrbit::StateAt), keyed by the elements and t
// compared bit for bit, replaced round robin. A closed-loop control step asks ≈ 12 times for
// 5 distinct instants (the plant's and the controller's RK4 stages, kinematics, docking
// points); the state is a pure function of (elements, t), so a remembered one is the same bit
// for bit. Thread-local: StateAt stays reentrant, without locks.
constexpr int kRememberedStates = 4;
struct RememberedOrbitState {
  OrbitElements elements;
  double t = 0.0;
  bool valid = false;
  OrbitState state;
};
struct RememberedOrbitStates {
  std::array<RememberedOrbitState, kRememberedStates> entries;
  int next = 0;
};
thread_local RememberedOrbitStates remembered_orbit_states;

static_assert(sizeof(OrbitElements) == 7 * sizeof(double), "no padding: compared by memcmp");
bool SameBits(const OrbitElements& a, const OrbitElements& b) {
  return std::memcmp(&a, &b, sizeof(OrbitElements)) == 0;
}

}  // namespace

OrbitState KeplerOrbit::StateAt(double t) const {
  RememberedOrbitStates& memo = remembered_orbit_states;
  for (const RememberedOrbitState& entry : memo.entries) {
    if (entry.valid && std::memcmp(&entry.t, &t, sizeof(double)) == 0 &&
        SameBits(entry.elements, elements_)) {
      return entry.state;
    }
  }
  RememberedOrbitState& slot = memo.entries[static_cast<std::size_t>(memo.next)];
  memo.next = (memo.next + 1) % kRememberedStates;
  slot.elements = elements_;
  slot.t = t;
  slot.valid = false;  // until filled below

  const double e = elements_.eccentricity;
  const double a = elements_.semi_major_axis;
  const double mu = elements_.mu;
  double turns = 0.0;
  const double M = ReduceAngle(mean_anomaly_at_epoch_ + mean_motion_ * t, &turns);
  const double E = SolveKeplerEquation(M, e);
  const double nu = TrueFromEccentric(E, e);  // (−π, π], same revolution as M

  const double p = a * (1.0 - e * e);
  const double h = std::sqrt(mu * p);
  const double cn = std::cos(nu), sn = std::sin(nu);
  OrbitState s;
  s.true_anomaly = nu + kTwoPi * turns;
  s.radius = p / (1.0 + e * cn);
  s.radius_rate = std::sqrt(mu / p) * e * sn;
  s.anomaly_rate = h / (s.radius * s.radius);
  s.anomaly_acceleration = -2.0 * h * s.radius_rate / (s.radius * s.radius * s.radius);

  const Matrix3d& R_IP = R_IP_;
  // O axes in I: x = r̂, y = ĥ × r̂ (in-plane, along the motion), z = ĥ.
  const Vector3d x_I = R_IP * Vector3d(cn, sn, 0.0);
  const Vector3d y_I = R_IP * Vector3d(-sn, cn, 0.0);
  const Vector3d z_I = R_IP.col(2);
  s.R_OI.row(0) = x_I.transpose();
  s.R_OI.row(1) = y_I.transpose();
  s.R_OI.row(2) = z_I.transpose();
  s.r_I = s.radius * x_I;
  const double vscale = std::sqrt(mu / p);
  s.v_I = R_IP * Vector3d(-vscale * sn, vscale * (e + cn), 0.0);
  slot.state = s;
  slot.valid = true;
  return s;
}

OrbitElements KeplerOrbit::CartesianToElements(const Vector3d& r_I, const Vector3d& v_I,
                                               double mu) {
  const double r = r_I.norm();
  const double v2 = v_I.squaredNorm();
  const Vector3d h_I = r_I.cross(v_I);
  const double h = h_I.norm();
  TUMBLEDOCK_CHECK(r > 0.0 && h > 0.0, "degenerate state: |r| = " + std::to_string(r) +
                                           ", |h| = " + std::to_string(h));
  const Vector3d h_hat = h_I / h;
  const Vector3d e_I = ((v2 - mu / r) * r_I - r_I.dot(v_I) * v_I) / mu;
  const double e = e_I.norm();
  const double inv_a = 2.0 / r - v2 / mu;
  TUMBLEDOCK_CHECK(inv_a > 0.0 && e < 1.0, "not a bound orbit: e = " + std::to_string(e));

  OrbitElements el;
  el.mu = mu;
  el.semi_major_axis = 1.0 / inv_a;
  el.eccentricity = e;
  el.inclination = std::atan2(std::hypot(h_hat.x(), h_hat.y()), h_hat.z());
  // Node line n = ẑ × ĥ; for i = 0 the node is taken along the I x axis.
  Vector3d n_I(-h_hat.y(), h_hat.x(), 0.0);
  constexpr double kDegenerate = 1e-14;  // |sin i| or e below this: angle undefined
  if (n_I.norm() < kDegenerate) {
    n_I = Vector3d::UnitX();
    el.raan = 0.0;
  } else {
    n_I.normalize();
    el.raan = std::atan2(n_I.y(), n_I.x());
  }
  const Vector3d m_I = h_hat.cross(n_I);  // in-plane, 90° ahead of the node
  const Vector3d r_hat = r_I / r;
  const double u = std::atan2(r_hat.dot(m_I), r_hat.dot(n_I));  // argument of latitude
  if (e < kDegenerate) {
    el.argument_of_perigee = 0.0;
    el.true_anomaly_at_epoch = u;
  } else {
    el.argument_of_perigee = std::atan2(e_I.dot(m_I), e_I.dot(n_I));
    const Vector3d e_hat = e_I / e;
    el.true_anomaly_at_epoch = std::atan2(e_hat.cross(r_hat).dot(h_hat), e_hat.dot(r_hat));
  }
  return el;
}

}  // namespace tumbledock::dynamics
