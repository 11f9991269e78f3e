#pragma once
/// Classical fixed-step fourth-order Runge–Kutta step (local error O(h⁵), global O(h⁴)):
///   k1 = f(t, x),             k2 = f(t + h/2, x + h/2·k1),
///   k3 = f(t + h/2, x + h/2·k2), k4 = f(t + h, x + h·k3),
///   x(t + h) ≈ x + h/6·(k1 + 2·k2 + 2·k3 + k4).
/// `f(t, x)` returns dx/dt as a `Vector` (t in the caller's time unit, h in the same unit).
/// With a fixed-size Eigen `Vector` nothing is allocated. No renormalisation of any part of x is
/// done here (quaternions, momentum envelopes): that is the caller's policy after the step.
namespace tumbledock::math {

template <class Vector, class Derivative>
Vector Rk4Step(const Derivative& f, double t, const Vector& x, double h) {
  const double half = 0.5 * h;
  const Vector k1 = f(t, x);
  const Vector x2 = x + half * k1;
  const Vector k2 = f(t + half, x2);
  const Vector x3 = x + half * k2;
  const Vector k3 = f(t + half, x3);
  const Vector x4 = x + h * k3;
  const Vector k4 = f(t + h, x4);
  const Vector sum = k1 + 2.0 * k2 + 2.0 * k3 + k4;
  return x + (h / 6.0) * sum;
}

}  // namespace tumbledock::math
