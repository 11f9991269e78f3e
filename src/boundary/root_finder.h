#pragma once
/// Where an increasing-in-the-large scalar function f crosses zero: the critical debris spin
/// ω_crit at which the worst-case peak wheel momentum reaches H_max, f(ω) = peak(ω) − H_max.
///
/// 1. Bracketing. f is evaluated at the initial interval [x_lo, x_hi]. While f(x_lo) ≥ 0 the lower
///    end moves down by the current width (the width growing by `expand_factor` each time), never
///    below x_min; while f(x_hi) < 0 the upper end moves up the same way, never above x_max. A
///    bracket is a pair with f(a) < 0 ≤ f(b).
/// 2. Root. Brent–Dekker (inverse quadratic / secant steps inside the bracket, bisection whenever
///    a step would not shrink the bracket fast enough), so the bracket shrinks at least
///    geometrically even for a step-like f. Stops when the bracket is narrower than
///    2·max(x_tolerance_abs, x_tolerance_rel·|x|) or |f| ≤ f_tolerance.
/// No bracket is a result, not a fake root: f ≥ 0 already at x_min (kBelowRange: ω_crit ≤ x_min,
/// censored from above) or f < 0 still at x_max (kAboveRange: ω_crit > x_max, censored from below).
/// A non-finite f(x) stops the search with kNonFinite. f may be expensive (each value is a
/// worst-case search of closed-loop simulations): every evaluation is kept in `history`.
#include <functional>
#include <string>
#include <vector>

namespace tumbledock::boundary {

enum class RootStatus {
  kConverged,        ///< a root within the tolerances
  kBelowRange,       ///< f(x_min) ≥ 0: the root is at or below x_min
  kAboveRange,       ///< f(x_max) < 0: no crossing up to x_max
  kMaxEvaluations,   ///< the budget ran out; `root` is the best estimate inside the bracket
  kNonFinite,        ///< f returned NaN or ±inf
};
const char* ToString(RootStatus status);

struct RootSettings {
  double x_lo = 0.0;               ///< initial bracket, lower end (x_min ≤ x_lo < x_hi)
  double x_hi = 1.0;               ///< initial bracket, upper end (≤ x_max)
  double x_min = 0.0;              ///< the bracket never extends below
  double x_max = 1.0;              ///< ... or above
  double expand_factor = 1.6;      ///< growth of the step while bracketing (> 1)
  double x_tolerance_abs = 1e-6;   ///< absolute tolerance on the root (x's unit)
  double x_tolerance_rel = 0.0;    ///< relative tolerance on the root
  double f_tolerance = 0.0;        ///< stop when |f(x)| ≤ this (f's unit; 0: only the bracket)
  int max_evaluations = 40;        ///< bracketing and root steps together (≥ 2)
  /// Empty when valid, else what is wrong (for the caller's ConfigError).
  std::string Validate() const;
};

struct RootEvaluation {
  double x = 0.0;
  double f = 0.0;
};

struct RootResult {
  RootStatus status = RootStatus::kNonFinite;
  double root = 0.0;   ///< best estimate (kConverged, kMaxEvaluations); the range end otherwise
  double lower = 0.0;  ///< final bracket: f(lower) < 0 (kConverged, kMaxEvaluations)
  double upper = 0.0;  ///< f(upper) ≥ 0
  double f_root = 0.0;  ///< f at `root` when evaluated there
  int evaluations = 0;
  std::vector<RootEvaluation> history;  ///< in evaluation order
  std::string message;                  ///< why it stopped, in words
  bool HasRoot() const {
    return status == RootStatus::kConverged || status == RootStatus::kMaxEvaluations;
  }
};

using ScalarFunction = std::function<double(double)>;

/// Brackets and finds the sign change of f (see above). Throws std::invalid_argument for
/// settings that Validate() rejects.
RootResult FindSignChange(const ScalarFunction& f, const RootSettings& settings);

}  // namespace tumbledock::boundary
