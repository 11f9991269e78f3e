#include "boundary/boundary_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <limits>

#include "analysis/sampling.h"
#include "boundary/point_record.h"
#include "boundary/point_search.h"
#include "engine/batch.h"
#include "core/constants.h"

namespace tumbledock::boundary {
namespace {

/// Runs independent tasks on the engine, task k filling slot k of `slots` (a point or a case, its
/// `error` included: a task catches its own failure, so the whole record crosses MPI ranks).
/// `finished(k)` follows each task, serialised; on rank 0 it sees every rank's tasks.
template <typename Slot, typename Record, typename FromRecord>
void RunTasks(Slot* slots, long n, int threads, const std::function<void(long)>& task,
              Record record, FromRecord from_record, const std::function<void(long)>& finished) {
  const engine::BatchCodec codec{
      [&](long k) { return ToBytes(record(slots[k])); },
      [&](long k, const std::string& bytes) { slots[k] = from_record(FromBytes(bytes)); }};
  engine::BatchOptions options;
  options.threads = threads;
  options.codec = &codec;
  options.on_finished = finished;
  engine::RethrowFirstFailure(engine::RunBatch(n, task, options));
}

/// "" when f returns, else the message of what it threw.
std::string Failure(const std::function<void()>& f) {
  try {
    f();
    return "";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
}

/// Philox stream of the verification coordinates (distinct from every campaign stream).
constexpr std::uint32_t kVerificationStream = 0x76e1f1u;
/// Seed stream of the surface verification's independent searches (point_search.h StreamSeed).
constexpr std::uint64_t kSurfaceCheckStream = 0x5F1E;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

bool BoundaryRun::InFitBox(const std::vector<double>& z) const {
  if (fit_box_min.size() != z.size()) return false;
  for (std::size_t j = 0; j < z.size(); ++j) {
    // A relative slack so that a box edge (a grid value) counts as inside.
    const double slack = 1e-9 * (1.0 + std::abs(fit_box_max[j] - fit_box_min[j]));
    if (z[j] < fit_box_min[j] - slack || z[j] > fit_box_max[j] + slack) return false;
  }
  return true;
}

namespace {

/// The steps of one boundary run, in order: search points, check them, fit, verify; refinement
/// rounds repeat them for the points a verification added.
class Runner {
 public:
  Runner(const BoundaryJob& s, const BoundaryOptions& options, BoundaryRun* run)
      : s_(s), b_(s.boundary), options_(options), run_(*run),
        start_(std::chrono::steady_clock::now()) {}

  double Elapsed() const { return Seconds(start_); }

  /// Root searches of the points [first, end), each warm-started from warm[i − first] (if any).
  void SearchPoints(long first, const std::vector<std::vector<std::vector<double>>>& warm) {
    const long n = static_cast<long>(run_.points.size()) - first;
    BoundaryPoint* points = run_.points.data() + first;
    RunTasks(points, n, options_.threads, [&](long k) {
      BoundaryPoint& p = points[k];
      p.error = Failure([&] {
        SearchRoot(s_, b_.spin, k < static_cast<long>(warm.size()) ? warm[static_cast<std::size_t>(k)]
                                                                 : std::vector<std::vector<double>>{},
                   &p);
      });
    }, PointRecord, PointFromRecord, [&](long k) {
      if (!options_.progress) return;
      const BoundaryPoint& p = points[k];
      std::ostringstream note;
      note << "point " << p.index << " (" << Describe(p.coordinates) << "): ";
      if (!p.error.empty()) {
        note << "failed: " << p.error;
      } else {
        note << ToString(p.root.status);
        if (p.root.HasRoot()) note << ", omega_crit = " << p.root.root << " deg/s";
        note << " after " << p.root.evaluations << " spins, " << p.simulations << " simulations";
      }
      note << " (" << Elapsed() << " s)";
      engine::Note(options_.progress, note.str());
    });
  }

  /// Independent check (and correction after a counterexample) of the points [first, end) with a
  /// root. Each check reads only the other points' results from before this step, gathered
  /// first: thread-count independent.
  void CheckPoints(long first) {
    const long end = static_cast<long>(run_.points.size());
    std::vector<std::vector<std::vector<double>>> neighbour_worst;
    std::vector<long> before;
    for (long i = first; i < end; ++i) {
      const BoundaryPoint& p = run_.points[static_cast<std::size_t>(i)];
      neighbour_worst.push_back(NeighbourWorstPoints(b_, run_.points, p.coordinates, i));
      before.push_back(p.simulations);
    }
    BoundaryPoint* points = run_.points.data() + first;
    RunTasks(points, end - first, options_.threads, [&](long k) {
      BoundaryPoint& p = points[k];
      if (!p.HasRoot()) return;
      const std::string error = Failure(
          [&] { CheckAndCorrect(s_, neighbour_worst[static_cast<std::size_t>(k)], s_.seed, &p); });
      if (p.error.empty()) p.error = error;
    }, PointRecord, PointFromRecord, [&](long k) {
      const BoundaryPoint& p = points[k];
      if (!options_.progress || !p.Corrected()) return;
      std::ostringstream note;
      note << "point " << p.index << " corrected: omega_crit " << p.uncorrected_roots.front()
           << " -> "
           << (p.HasRoot() ? std::to_string(p.root.root) : std::string(ToString(p.root.status)))
           << " deg/s (" << Elapsed() << " s)";
      engine::Note(options_.progress, note.str());
    });
    for (long k = 0; k < end - first; ++k) {
      run_.check_simulations += points[k].simulations - before[static_cast<std::size_t>(k)];
    }
  }

  /// Fits the surface to every point with a root (censored, failed and excluded points counted).
  void Fit() {
    std::vector<std::vector<double>> z;
    std::vector<double> omega;
    long censored = 0, failed = 0, below_branch = 0;
    for (const BoundaryPoint& p : run_.points) {
      if (p.HasRoot() && p.root.root < b_.fit.exclude_below_deg_s) {
        ++below_branch;
      } else if (p.HasRoot()) {
        z.push_back(p.coordinates);
        omega.push_back(p.root.root);
      } else if (p.error.empty() && p.root.status != RootStatus::kNonFinite) {
        ++censored;
      } else {
        ++failed;
      }
    }
    const SurfaceModelSpec model = b_.SurfaceModel(s_.simulation);
    FitSettings fs;
    fs.loss = b_.fit.loss;
    fs.loss_scale = b_.fit.loss_scale;
    fs.cv_folds = b_.fit.cv_folds;
    fs.seed = s_.seed;
    run_.fit.reset();
    run_.fit_message = std::to_string(z.size()) + " points with a root; " +
                       std::to_string(censored) + " censored and " + std::to_string(failed) +
                       " failed points excluded";
    if (b_.fit.exclude_below_deg_s > 0.0) {
      run_.fit_message += "; " + std::to_string(below_branch) + " points with omega_crit below " +
                          std::to_string(b_.fit.exclude_below_deg_s) +
                          " deg/s (exclude_below_deg_s) reported but not fitted";
    }
    if (static_cast<int>(z.size()) < model.CoefficientCount()) {
      run_.fit_message += "; too few to determine " + std::to_string(model.CoefficientCount()) +
                          " coefficients: no fit";
    } else {
      try {
        run_.fit = FitSurface(model, z, omega, fs);
      } catch (const std::exception& e) {
        run_.fit_message += std::string("; fit failed: ") + e.what();
      }
    }
    if (run_.fit && run_.fit_box_min.empty()) {
      // The box of the design's fitted points; refinement points lie inside it.
      run_.fit_box_min = run_.fit_box_max = z.front();
      for (const std::vector<double>& zi : z) {
        for (std::size_t j = 0; j < zi.size(); ++j) {
          run_.fit_box_min[j] = std::min(run_.fit_box_min[j], zi[j]);
          run_.fit_box_max[j] = std::max(run_.fit_box_max[j], zi[j]);
        }
      }
    }
    engine::Note(options_.progress, "fit: " + run_.fit_message);
  }

  /// Verification round `round` of the current fit on both sides of the surface, by the
  /// independent search warm-started from the worst points of the boundary points nearest z_v.
  /// Each round draws its own coordinates and seeds: a refined surface is tested on points it
  /// was not made from.
  VerificationRound Verify(int round) {
    VerificationRound out;
    out.round = round;
    if (run_.fit) {
      out.fit_rms = run_.fit->rms_residual;
      out.fit_cv_rms = run_.fit->cv_rms;
      out.fitted_points = run_.fit->points;
    }
    const long nv = b_.verification.points;
    if (!run_.fit) {
      out.message = "no fit: nothing to verify";
      return out;
    }
    if (nv <= 0) {
      out.message = "no verification points requested";
      return out;
    }
    // Where the check means something: inside the box spanned by the points the surface was
    // fitted to (no extrapolation into censored corners), and where the fitted spin is at least
    // min_spin (a ±3% band narrower than the points' root tolerance tests the root finder, not
    // the surface). Candidates are drawn by Philox (seed, v) until nv are accepted or 50·nv were
    // tried.
    const SurfaceModelSpec& model = run_.fit->model;
    const std::vector<double>& lo = run_.fit_box_min;
    const std::vector<double>& hi = run_.fit_box_max;
    const std::uint32_t stream = kVerificationStream + static_cast<std::uint32_t>(round);
    long accepted = 0;
    for (long v = 0; accepted < nv && v < 50 * nv; ++v, ++out.drawn) {
      std::vector<double> zv;
      for (std::size_t j = 0; j < b_.coordinates.size(); ++j) {
        const double u = analysis::PhiloxUniform(s_.seed, static_cast<std::uint64_t>(v),
                                                 static_cast<std::uint32_t>(j), stream);
        zv.push_back(lo[j] + u * (hi[j] - lo[j]));
      }
      const double w = PredictSurface(model, run_.fit->coefficients, zv);
      if (!std::isfinite(w) || w < std::max(b_.verification.min_spin_deg_s, 1e-9)) {
        ++out.skipped_low_spin;
        continue;
      }
      ++accepted;
      for (int side = 0; side < 2; ++side) {
        VerificationCase c;
        c.index = v;
        c.coordinates = zv;
        c.omega_fit = w;
        c.expected_saturated = side == 1;
        c.spin_deg_s = w * (side == 1 ? b_.verification.outside_factor : b_.verification.inside_factor);
        out.cases.push_back(c);
      }
    }
    std::string box;
    for (std::size_t j = 0; j < b_.coordinates.size(); ++j) {
      box += (j ? ", " : "") + b_.coordinates[j].name + " in [" + std::to_string(lo[j]) + ", " +
             std::to_string(hi[j]) + "]";
    }
    out.message = (round > 0 ? "round " + std::to_string(round) + ": " : std::string()) +
                  std::to_string(out.drawn) + " candidates drawn in the fitted points' box (" + box +
                  "); " + std::to_string(out.skipped_low_spin) +
                  " skipped (fitted spin undefined or below min_spin_deg_s = " +
                  std::to_string(b_.verification.min_spin_deg_s) + "); ";
    const std::uint64_t seeds = kSurfaceCheckStream + static_cast<std::uint64_t>(round);
    RunTasks(out.cases.data(), static_cast<long>(out.cases.size()), options_.threads, [&](long k) {
      VerificationCase& c = out.cases[static_cast<std::size_t>(k)];
      if (!std::isfinite(c.spin_deg_s) || c.spin_deg_s <= 0.0) {
        c.error = "the fitted surface is undefined or not positive here";
        return;
      }
      c.error = Failure([&] {
        c.outcome = IndependentWorstCaseAtSpin(s_, c.coordinates, c.spin_deg_s,
                                               NeighbourWorstPoints(b_, run_.points, c.coordinates),
                                               StreamSeed(s_.seed, seeds, static_cast<std::uint64_t>(k)));
        c.correct = c.outcome.saturated == c.expected_saturated;
      });
    }, CaseRecord, CaseFromRecord, {});
    for (const VerificationCase& c : out.cases) {
      if (c.error.empty()) {
        ++out.ran;
        out.correct += c.correct;
      }
    }
    out.message += std::to_string(out.correct) + " of " + std::to_string(out.ran) +
                   " verification runs classified correctly";
    engine::Note(options_.progress, "verification: " + out.message);
    return out;
  }

  /// Adds a boundary point at each verification point with a misclassified run (round `round`
  /// added it), warm-started from the saturating member an inside run found. Returns the index
  /// of the first point added and their warm starts.
  long AddPointsFrom(const VerificationRound& v, int round,
                     std::vector<std::vector<std::vector<double>>>* warm) {
    const long first = static_cast<long>(run_.points.size());
    for (std::size_t k = 0; k < v.cases.size(); ++k) {
      const VerificationCase& c = v.cases[k];
      if (!c.error.empty() || c.correct) continue;
      // Both runs of one verification point are adjacent; one new point per verification point.
      const bool have = static_cast<long>(run_.points.size()) > first &&
                        run_.points.back().coordinates == c.coordinates;
      if (!have) {
        BoundaryPoint p;
        p.index = static_cast<long>(run_.points.size());
        p.coordinates = c.coordinates;
        p.round = round;
        run_.points.push_back(p);
        warm->emplace_back();
      }
      if (c.outcome.saturated && !c.outcome.worst_x.empty()) warm->back().push_back(c.outcome.worst_x);
    }
    return first;
  }

 private:
  std::string Describe(const std::vector<double>& z) const {
    std::string t;
    for (std::size_t j = 0; j < z.size(); ++j) {
      t += (j ? ", " : "") + b_.coordinates[j].name + " = " + std::to_string(z[j]);
    }
    return t;
  }

  const BoundaryJob& s_;
  const boundary::BoundarySpec& b_;
  const BoundaryOptions& options_;
  BoundaryRun& run_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

double VerificationRound::CorrectFraction() const {
  return ran > 0 ? static_cast<double>(correct) / static_cast<double>(ran)
                 : std::numeric_limits<double>::quiet_NaN();
}

long BoundarySimulationCeiling(const BoundaryJob& s) {
  const BoundaryVerificationSpec& v = s.boundary.verification;
  const long points = static_cast<long>(s.boundary.PointCoordinates(s.seed).size()) +
                      v.refinement_rounds * v.points;
  const long cases = (1 + v.refinement_rounds) * 2 * v.points;
  return points * PointSimulationCeiling(s) + cases * IndependentSearchCeiling(s);
}

BoundaryRun RunBoundaryStudy(const BoundaryJob& s, const BoundaryOptions& options) {
  const boundary::BoundarySpec& b = s.boundary;
  BoundaryRun run;
  run.physical_bound_deg_s =
      b.wheel_momentum_max / s.boundary.SurfaceModel(s.simulation).chaser_inertia * kRadToDeg;
  Runner runner(s, options, &run);

  // 1–3. The design's points: a root search of worst cases each, its independent check, the fit.
  const std::vector<std::vector<double>> coordinates = b.PointCoordinates(s.seed);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    BoundaryPoint p;
    p.index = static_cast<long>(i);
    p.coordinates = coordinates[i];
    run.points.push_back(p);
  }
  runner.SearchPoints(0, {});
  runner.CheckPoints(0);
  runner.Fit();

  // 4. Verification, and refinement: every verification point with a misclassified run becomes
  // a boundary point (its root searched from the counterexample, checked), the surface is fitted
  // again and verified on fresh points, until a round classifies every run correctly or
  // refinement_rounds rounds were spent. The last round is the reported verification.
  for (int round = 0;; ++round) {
    run.verification_rounds.push_back(runner.Verify(round));
    const VerificationRound& v = run.verification_rounds.back();
    if (!run.fit || v.ran == v.correct || round >= b.verification.refinement_rounds) break;
    std::vector<std::vector<std::vector<double>>> warm;
    const long first = runner.AddPointsFrom(v, round + 1, &warm);
    run.verification_rounds.back().points_added = static_cast<long>(run.points.size()) - first;
    engine::Note(options.progress,
                 "refinement round " + std::to_string(round + 1) + ": " +
                     std::to_string(run.points.size() - static_cast<std::size_t>(first)) +
                     " boundary points added where the verification failed");
    runner.SearchPoints(first, warm);
    runner.CheckPoints(first);
    runner.Fit();
  }

  // Totals.
  for (const BoundaryPoint& p : run.points) {
    run.simulations += p.simulations;
    if (p.checks.empty()) continue;
    ++run.points_checked;
    if (!p.checks.front().counterexample) ++run.points_passed_first_check;
    if (p.Corrected()) ++run.points_corrected;
    if (!p.Verified()) ++run.points_unresolved;
  }
  for (const VerificationRound& v : run.verification_rounds) {
    for (const VerificationCase& c : v.cases) run.simulations += c.outcome.simulations;
  }
  if (options.progress) {
    std::ostringstream note;
    note << "independent check: " << run.points_passed_first_check << " of " << run.points_checked
         << " points passed, " << run.points_corrected << " corrected, " << run.points_unresolved
         << " unresolved (" << run.check_simulations << " simulations)";
    engine::Note(options.progress, note.str());
  }
  run.wall_time = runner.Elapsed();
  return run;
}

}  // namespace tumbledock::boundary
