#include "boundary/root_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tumbledock::boundary {
namespace {

/// f ≥ 0 counts as "saturated" (the upper side of the bracket).
bool Upper(double f) { return f >= 0.0; }

std::string Num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace

const char* ToString(RootStatus status) {
  switch (status) {
    case RootStatus::kConverged: return "converged";
    case RootStatus::kBelowRange: return "below_range";
    case RootStatus::kAboveRange: return "above_range";
    case RootStatus::kMaxEvaluations: return "max_evaluations";
    case RootStatus::kNonFinite: return "non_finite";
  }
  return "unknown";
}

std::string RootSettings::Validate() const {
  if (!(std::isfinite(x_min) && std::isfinite(x_max) && std::isfinite(x_lo) && std::isfinite(x_hi)))
    return "the spin range must be finite";
  if (!(x_min <= x_lo && x_lo < x_hi && x_hi <= x_max))
    return "needs x_min <= x_lo < x_hi <= x_max, got " + Num(x_min) + ", " + Num(x_lo) + ", " +
           Num(x_hi) + ", " + Num(x_max);
  if (!(expand_factor > 1.0)) return "expand_factor must be > 1";
  if (!(x_tolerance_abs > 0.0 || x_tolerance_rel > 0.0))
    return "a positive absolute or relative tolerance is needed";
  if (x_tolerance_abs < 0.0 || x_tolerance_rel < 0.0 || f_tolerance < 0.0)
    return "tolerances must be >= 0";
  if (max_evaluations < 2) return "max_evaluations must be >= 2";
  return "";
}

RootResult FindSignChange(const ScalarFunction& f, const RootSettings& s) {
  const std::string invalid = s.Validate();
  if (!invalid.empty()) throw std::invalid_argument("root finder: " + invalid);

  RootResult result;
  bool non_finite = false;
  auto eval = [&](double x) {
    const double y = f(x);
    ++result.evaluations;
    result.history.push_back({x, y});
    if (!std::isfinite(y)) non_finite = true;
    return y;
  };
  auto stop_non_finite = [&](double x) {
    result.status = RootStatus::kNonFinite;
    result.root = x;
    result.message = "f(" + Num(x) + ") is not finite";
    return result;
  };
  auto out_of_budget = [&] { return result.evaluations >= s.max_evaluations; };

  // 1. Bracketing.
  double a = s.x_lo, b = s.x_hi;
  double fa = eval(a);
  if (non_finite) return stop_non_finite(a);
  double width = b - a;
  while (Upper(fa)) {
    if (a <= s.x_min) {
      result.status = RootStatus::kBelowRange;
      result.root = result.lower = result.upper = s.x_min;
      result.f_root = fa;
      result.message = "f >= 0 already at the lower end " + Num(s.x_min) +
                       ": the crossing is at or below it (censored)";
      return result;
    }
    if (out_of_budget()) break;
    b = a;  // f(b) ≥ 0: keep it as the upper end
    a = std::max(s.x_min, a - width);
    width *= s.expand_factor;
    fa = eval(a);
    if (non_finite) return stop_non_finite(a);
  }
  double fb = 0.0;
  if (Upper(fa)) {
    result.status = RootStatus::kMaxEvaluations;
    result.root = result.lower = result.upper = a;
    result.message = "budget spent while bracketing downwards";
    return result;
  }
  if (result.history.size() > 1) {
    fb = result.history[result.history.size() - 2].f;  // the previous lower end, f ≥ 0
  } else {
    if (out_of_budget()) {
      result.status = RootStatus::kMaxEvaluations;
      result.root = result.lower = a;
      result.upper = s.x_max;
      result.message = "budget spent before the upper end was evaluated";
      return result;
    }
    fb = eval(b);
    if (non_finite) return stop_non_finite(b);
    width = b - a;
    while (!Upper(fb)) {
      if (b >= s.x_max) {
        result.status = RootStatus::kAboveRange;
        result.root = result.lower = result.upper = s.x_max;
        result.f_root = fb;
        result.message = "f < 0 still at the upper end " + Num(s.x_max) +
                         ": no crossing in range (censored)";
        return result;
      }
      if (out_of_budget()) {
        result.status = RootStatus::kMaxEvaluations;
        result.root = result.lower = result.upper = b;
        result.message = "budget spent while bracketing upwards";
        return result;
      }
      a = b;
      fa = fb;
      b = std::min(s.x_max, b + width);
      width *= s.expand_factor;
      fb = eval(b);
      if (non_finite) return stop_non_finite(b);
    }
  }

  // 2. Brent–Dekker on [a, b], f(a) < 0 ≤ f(b). The bracket is always [b, c] (either order);
  // b is the best estimate.
  double c = a, fc = fa;
  double d = b - a, e = d;
  const double eps = std::numeric_limits<double>::epsilon();
  for (;;) {
    if (Upper(fb) == Upper(fc)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * eps * std::abs(b) +
                       0.5 * std::max(s.x_tolerance_abs, s.x_tolerance_rel * std::abs(b));
    const double m = 0.5 * (c - b);
    const bool small_f = fb == 0.0 || std::abs(fb) <= s.f_tolerance;
    if (std::abs(m) <= tol || small_f || out_of_budget()) {
      result.status = (std::abs(m) <= tol || small_f) ? RootStatus::kConverged
                                                       : RootStatus::kMaxEvaluations;
      result.root = b;
      result.f_root = fb;
      result.lower = Upper(fb) ? c : b;
      result.upper = Upper(fb) ? b : c;
      std::ostringstream msg;
      msg << (result.status == RootStatus::kMaxEvaluations ? "budget spent; " : "")
          << (small_f ? "|f| within its tolerance" : "bracket within the tolerance") << " after "
          << result.evaluations << " evaluations, bracket [" << Num(std::min(b, c)) << ", "
          << Num(std::max(b, c)) << "]";
      result.message = msg.str();
      return result;
    }
    if (std::abs(e) < tol || std::abs(fa) <= std::abs(fb)) {
      d = e = m;  // bisection
    } else {
      double p, q;
      const double sr = fb / fa;
      if (a == c) {
        p = 2.0 * m * sr;  // secant
        q = 1.0 - sr;
      } else {             // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = sr * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (sr - 1.0);
      }
      if (p > 0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;
      }
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = eval(b);
    if (non_finite) return stop_non_finite(b);
  }
}

}  // namespace tumbledock::boundary
