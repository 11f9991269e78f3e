#pragma once
/// Tolerances shared by several test files, each with the reason for its value. A tolerance
/// that only one test needs stays beside that test.

namespace tumbledock::test_support {

/// RK4's observed order from the errors at h, h/2, h/4, far above round-off: 4 within the usual
/// pre-asymptotic spread.
inline constexpr double kRk4OrderLow = 3.8;
inline constexpr double kRk4OrderHigh = 4.2;

/// Trajectory samples sit on the control grid t_k = k·T_c (T_c = 0.1 s, 10 Hz): half a period
/// separates "at or before t_k" from "after" without comparing floating-point times for
/// equality [s].
inline constexpr double kHalfControlPeriod = 0.05;

/// A margin times a demand (or any one product of decimal inputs): a few ulp (relative).
inline constexpr double kProductTolerance = 1e-12;

}  // namespace tumbledock::test_support
