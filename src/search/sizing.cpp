#include "search/sizing.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/constants.h"
#include "scenario/case_parameters.h"

namespace tumbledock::search {
namespace {

/// The largest spin of a set [deg/s] (its upper bound, or the fixed value, or the base spin).
double LargestSpin(const scenario::SimulationSpec& base, const UncertainSet& set) {
  const SearchParameter* p = set.Find("debris_spin_deg_s");
  if (p == nullptr) return base.initial.w_DI_D.norm() / kDegToRad;
  return p->Searched() ? p->upper[0] : p->fixed[0];
}

}  // namespace

sim::RunMetrics SimulateWithWheel(const scenario::SimulationSpec& base, const UncertainSet& set,
                                  const std::vector<double>& x, double wheel_momentum,
                                  double wheel_torque, bool assumed_misalignment_follows_true) {
  scenario::SimulationSpec spec = SpecAt(base, set, x, assumed_misalignment_follows_true);
  spec.plant.limits.wheel_momentum = wheel_momentum;
  spec.plant.limits.wheel_torque = wheel_torque;
  return scenario::RunCase(spec).metrics;
}

long SizingSimulationCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const SizingSpec& sizing, const WorstCaseSettings& settings) {
  WorstCaseSettings row = settings;
  row.optimiser.random_comparison = false;
  // A row after the first starts from the previous row's worst point instead of the warm starts.
  const long warm = std::max<long>(1, static_cast<long>(settings.warm_starts.size()));
  row.warm_starts.clear();
  const long rows = static_cast<long>(sizing.spin_max_deg_s.size());
  return WorstCaseCeiling(base, set, settings) + 1 + rows * WorstCaseCeiling(base, set, row, warm);
}

SizingResult SizeWheel(const scenario::SimulationSpec& base, const UncertainSet& set,
                       const search::SizingSpec& sizing, const WorstCaseSettings& settings,
                       std::uint64_t seed, int threads, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SizingResult r;
  r.worst = FindWorstCase(base, set, settings, seed, threads, progress);
  r.simulations += r.worst.evaluations + static_cast<long>(r.worst.search.random.size());
  // A wheel must cover every point seen: when the random comparison found a larger demand than
  // the search, that point sets the requirement (and is the one verified).
  std::vector<double> x_worst = r.worst.x;
  PointOutcome worst = r.worst.worst;
  if (r.worst.random_worst &&
      r.worst.random_worst->peak_demanded_wheel_momentum > worst.peak_demanded_wheel_momentum) {
    worst = *r.worst.random_worst;
    x_worst = r.worst.search.random_best_x;
    r.set_by_random_sample = true;
  }
  r.required_wheel_momentum = worst.peak_demanded_wheel_momentum;
  r.required_wheel_torque = worst.peak_wheel_torque;
  r.recommended_wheel_momentum = sizing.margin * r.required_wheel_momentum;
  r.recommended_wheel_torque = sizing.margin * r.required_wheel_torque;
  r.lower_bound = PhysicalLowerBound(base.plant.chaser.inertia_C, LargestSpin(base, set) * kDegToRad);
  r.verification = SimulateWithWheel(base, set, x_worst, r.recommended_wheel_momentum,
                                     r.recommended_wheel_torque,
                                     settings.assumed_misalignment_follows_true);
  ++r.simulations;
  // The wheel's job is not to saturate (the check). Capture within the time limit is a
  // property of the approach (controller, thrust, spin), not of the wheel: when the worst point
  // does not capture even with the envelope lifted, no wheel makes it capture, and the report
  // says so (worst_case_captures) instead of failing the sizing.
  r.verified = !r.verification.saturated &&
               r.verification.status != sim::RunStatus::kRiccatiFailure &&
               r.verification.status != sim::RunStatus::kDiverged;
  r.worst_case_captures = worst.captured;

  // The table: the same search with the largest spin at each value.
  const SearchParameter* spin = set.Find("debris_spin_deg_s");
  std::vector<double> last;
  for (const double s_max : sizing.spin_max_deg_s) {
    UncertainSet row_set = set;
    const double lo = spin != nullptr && spin->Searched() ? std::min(spin->lower[0], s_max) : s_max;
    row_set.SetRange("debris_spin_deg_s", lo, s_max);
    WorstCaseSettings s = settings;
    s.optimiser.random_comparison = false;
    if (!last.empty() && static_cast<int>(last.size()) == row_set.Dimensions()) s.warm_starts = {last};
    const Progress tagged = [&](const Evaluation& e) {
      if (!progress) return;
      Evaluation copy = e;
      copy.detail["sizing_spin_max_deg_s"] = s_max;
      progress(copy);
    };
    const WorstCaseResult w = FindWorstCase(base, row_set, s, seed, threads, tagged);
    last = w.x;
    SizingRow row;
    row.spin_max_deg_s = s_max;
    row.required_wheel_momentum = w.peak_demanded_wheel_momentum;
    row.required_wheel_torque = w.worst.peak_wheel_torque;
    row.lower_bound = PhysicalLowerBound(base.plant.chaser.inertia_C, s_max * kDegToRad);
    row.captured = w.worst.captured;
    row.evaluations = w.evaluations;
    row.worst_parameters = w.parameters;
    r.simulations += w.evaluations;
    r.table.push_back(row);
  }
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tumbledock::search
