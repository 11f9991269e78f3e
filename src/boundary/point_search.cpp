#include "boundary/point_search.h"

#include <algorithm>
#include <cmath>

#include "search/worst_case.h"

namespace tumbledock::boundary {
namespace {

/// Two warm starts closer than this (Euclidean, search coordinates) are one.
constexpr double kSameWarmStart = 1e-9;
/// The stream words of the checks' seeds (StreamSeed(seed, kCheckStream, point·64 + round)).
constexpr std::uint64_t kCheckStream = 0xC4EC;
/// A corrected root search starts from [kCorrectionLowerFraction·ω_v, ω_v] (ω_v saturates, by
/// the counterexample); the bracketing extends it downward when needed.
constexpr double kCorrectionLowerFraction = 0.8;

search::WorstCaseSettings InnerSettings(const BoundaryJob& s) {
  const boundary::BoundarySpec& b = s.boundary;
  search::WorstCaseSettings ws;
  ws.optimiser = s.search.optimiser;
  ws.optimiser.random_comparison = false;  // the boundary needs the worst case, not a benchmark
  ws.stop_above_wheel_momentum = b.wheel_momentum_max * (1.0 + b.stop_margin);
  ws.stop_at_first_saturation = b.stop_at_first_saturation;
  ws.assumed_misalignment_follows_true = s.assumed_misalignment_follows_true;
  ws.cache = s.cache;
  return ws;
}

/// The independent search of a check or a verification case (warm starts aside).
search::WorstCaseSettings IndependentSettings(const BoundaryJob& s) {
  const boundary::BoundaryVerificationSpec& v = s.boundary.verification;
  search::WorstCaseSettings ws = InnerSettings(s);
  ws.stop_at_first_saturation = true;  // one saturating member is the whole answer
  ws.optimiser.screening = v.independent_samples;
  ws.optimiser.max_evaluations = 0;  // no global algorithm: its fixed first samples (DIRECT's
                                     // centre and axes) are what the inner search already tried
  ws.optimiser.local_algorithm = v.independent_polishes > 0 ? "BOBYQA" : "none";
  ws.optimiser.local_starts = v.independent_polishes;
  ws.optimiser.local_evaluations = v.independent_polish_evaluations;
  return ws;
}

search::UncertainSet SetAt(const BoundaryJob& s, const std::vector<double>& z, double spin_deg_s) {
  const boundary::BoundarySpec& b = s.boundary;
  search::UncertainSet set = s.search.uncertain;
  for (std::size_t j = 0; j < b.coordinates.size(); ++j) set.Fix(b.coordinates[j].name, {z[j]});
  set.Fix("debris_spin_deg_s", {spin_deg_s});
  return set;
}

SpinEvaluation Summarise(const BoundaryJob& s, double spin_deg_s, const search::WorstCaseResult& w) {
  SpinEvaluation e;
  e.spin_deg_s = spin_deg_s;
  e.worst_peak = w.peak_demanded_wheel_momentum;
  e.saturated = w.peak_demanded_wheel_momentum > s.boundary.wheel_momentum_max;
  e.simulations = w.evaluations;
  e.worst_parameters = w.parameters;
  e.stop_reason = w.stop_reason;
  e.worst_x = w.x;
  for (const search::Evaluation& h : w.search.history) {
    if (h.detail.value("saturated", false)) {
      e.saturated_by = search::ToString(h.phase);
      break;
    }
  }
  return e;
}

void AddDistinct(const std::vector<double>& x, std::vector<std::vector<double>>* list) {
  if (x.empty()) return;
  for (const std::vector<double>& y : *list) {
    double d2 = 0.0;
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k) d2 += (x[k] - y[k]) * (x[k] - y[k]);
    if (y.size() == x.size() && std::sqrt(d2) < kSameWarmStart) return;
  }
  list->push_back(x);
}

/// The set of any point: the ceilings depend on its searched coordinates, not on their values.
search::UncertainSet AnySet(const BoundaryJob& s) {
  std::vector<double> z;
  for (const BoundaryCoordinate& c : s.boundary.coordinates) z.push_back(c.min);
  return SetAt(s, z, s.boundary.spin.x_lo);
}

}  // namespace

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xD1B54A32D192ED03ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

SpinEvaluation WorstCaseAtSpin(const BoundaryJob& s, const std::vector<double>& z,
                               double spin_deg_s, const std::vector<std::vector<double>>& warm) {
  search::WorstCaseSettings ws = InnerSettings(s);
  ws.warm_starts = warm;
  const search::UncertainSet set = SetAt(s, z, spin_deg_s);
  return Summarise(s, spin_deg_s, search::FindWorstCase(s.simulation, set, ws, s.seed, 1));
}

SpinEvaluation IndependentWorstCaseAtSpin(const BoundaryJob& s, const std::vector<double>& z,
                                          double spin_deg_s,
                                          const std::vector<std::vector<double>>& warm,
                                          std::uint64_t seed) {
  search::WorstCaseSettings ws = IndependentSettings(s);
  ws.warm_starts = warm;
  const search::UncertainSet set = SetAt(s, z, spin_deg_s);
  return Summarise(s, spin_deg_s, search::FindWorstCase(s.simulation, set, ws, seed, 1));
}

long IndependentSearchCeiling(const BoundaryJob& s) {
  // Warm starts: the point's counterexamples so far and its 2·D neighbours' worst points.
  const long warm = s.boundary.verification.max_corrections + 2 * static_cast<long>(s.boundary.coordinates.size());
  return search::WorstCaseCeiling(s.simulation, AnySet(s), IndependentSettings(s), warm);
}

long PointSimulationCeiling(const BoundaryJob& s) {
  const BoundarySpec& b = s.boundary;
  // Each spin's search: the point's extra warm starts (its counterexamples, or for a refinement
  // point the two runs of its verification point) and its latest spins' worst points.
  const long extra = std::max<long>(b.verification.max_corrections, 2);
  const long warm = extra + static_cast<long>(kSpinWarmStarts);
  const long root = b.spin.max_evaluations *
                    search::WorstCaseCeiling(s.simulation, AnySet(s), InnerSettings(s), warm);
  return (1 + b.verification.max_corrections) * (root + IndependentSearchCeiling(s));
}

void SearchRoot(const BoundaryJob& s, const RootSettings& settings,
                const std::vector<std::vector<double>>& extra_warm, BoundaryPoint* p) {
  const double H_max = s.boundary.wheel_momentum_max;
  p->root = FindSignChange(
      [&](double spin) {
        // Counterexamples first, then the worst points of the latest spins.
        std::vector<std::vector<double>> warm;
        for (const std::vector<double>& x : extra_warm) AddDistinct(x, &warm);
        const std::size_t limit = warm.size() + kSpinWarmStarts;
        for (auto e = p->evaluations.rbegin(); e != p->evaluations.rend() && warm.size() < limit; ++e) {
          AddDistinct(e->worst_x, &warm);
        }
        SpinEvaluation e = WorstCaseAtSpin(s, p->coordinates, spin, warm);
        p->simulations += e.simulations;
        const double f = e.worst_peak - H_max;
        p->evaluations.push_back(std::move(e));
        return f;
      },
      settings);
}

void CheckAndCorrect(const BoundaryJob& s, const std::vector<std::vector<double>>& neighbour_worst,
                     std::uint64_t seed, BoundaryPoint* p) {
  const boundary::BoundarySpec& b = s.boundary;
  std::vector<std::vector<double>> counterexamples;
  for (int round = 0; p->HasRoot(); ++round) {
    PointCheck c;
    c.spin_deg_s = b.verification.inside_factor * p->root.root;
    std::vector<std::vector<double>> warm = counterexamples;
    for (const std::vector<double>& x : neighbour_worst) AddDistinct(x, &warm);
    c.outcome = IndependentWorstCaseAtSpin(
        s, p->coordinates, c.spin_deg_s, warm,
        StreamSeed(seed, kCheckStream, static_cast<std::uint64_t>(p->index) * 64u + static_cast<std::uint64_t>(round)));
    c.counterexample = c.outcome.saturated;
    p->simulations += c.outcome.simulations;
    p->checks.push_back(c);
    if (!c.counterexample || round >= b.verification.max_corrections) return;

    // ω_crit ≤ ω_v for certain (a saturating member was simulated there): search below it, with
    // the counterexample tried first at every spin.
    AddDistinct(c.outcome.worst_x, &counterexamples);
    p->uncorrected_roots.push_back(p->root.root);
    RootSettings r = b.spin;
    r.x_hi = c.spin_deg_s;
    r.x_lo = std::max(r.x_min, kCorrectionLowerFraction * c.spin_deg_s);
    if (!(r.x_lo < r.x_hi)) r.x_lo = r.x_min;
    SearchRoot(s, r, counterexamples, p);
  }
}

std::vector<double> WorstPointNearRoot(const BoundaryPoint& p) {
  const SpinEvaluation* best = nullptr;
  for (const SpinEvaluation& e : p.evaluations) {
    if (e.worst_x.empty()) continue;
    if (e.saturated) {
      if (best == nullptr || !best->saturated || e.spin_deg_s < best->spin_deg_s) best = &e;
    } else if (best == nullptr || (!best->saturated && e.spin_deg_s > best->spin_deg_s)) {
      best = &e;
    }
  }
  return best != nullptr ? best->worst_x : std::vector<double>{};
}

std::vector<long> Neighbours(const boundary::BoundarySpec& b, const std::vector<BoundaryPoint>& points,
                             const std::vector<double>& zi, long exclude) {
  const std::size_t D = b.coordinates.size();
  std::vector<std::pair<double, long>> by_distance;
  for (long k = 0; k < static_cast<long>(points.size()); ++k) {
    const std::vector<double>& zk = points[static_cast<std::size_t>(k)].coordinates;
    if (k == exclude || zk.size() != D || zi.size() != D) continue;
    double d2 = 0.0;
    for (std::size_t j = 0; j < D; ++j) {
      const double w = b.coordinates[j].max - b.coordinates[j].min;
      const double d = (zk[j] - zi[j]) / w;
      d2 += d * d;
    }
    by_distance.emplace_back(d2, k);
  }
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<long> out;
  for (std::size_t k = 0; k < by_distance.size() && k < 2 * D; ++k) out.push_back(by_distance[k].second);
  return out;
}

std::vector<std::vector<double>> NeighbourWorstPoints(const boundary::BoundarySpec& b,
                                                      const std::vector<BoundaryPoint>& points,
                                                      const std::vector<double>& z, long exclude) {
  std::vector<std::vector<double>> out;
  for (const long k : Neighbours(b, points, z, exclude)) {
    std::vector<double> x = WorstPointNearRoot(points[static_cast<std::size_t>(k)]);
    if (!x.empty()) out.push_back(std::move(x));
  }
  return out;
}

}  // namespace tumbledock::boundary
