#include "boundary/boundary_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>

#include "analysis/sampling.h"
#include "boundary/parallel_points.h"
#include "boundary/point_search.h"
#include "core/constants.h"

namespace tumbledock::boundary {
namespace {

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

BoundaryRun RunBoundaryStudy(const study::Study& s, const BoundaryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const study::BoundarySpec& b = s.boundary;
  BoundaryRun run;
  run.physical_bound_deg_s =
      b.wheel_momentum_max / s.boundary.SurfaceModel(s.simulation).chaser_inertia * kRadToDeg;

  // 1. Boundary points: a root search of worst cases each.
  const std::vector<std::vector<double>> coordinates = b.PointCoordinates(s.seed);
  const long n = static_cast<long>(coordinates.size());
  run.points.resize(static_cast<std::size_t>(n));
  std::mutex progress_mutex;
  auto describe = [&](const std::vector<double>& z) {
    std::string t;
    for (std::size_t j = 0; j < z.size(); ++j) {
      t += (j ? ", " : "") + b.coordinates[j].name + " = " + std::to_string(z[j]);
    }
    return t;
  };
  for (long i = 0; i < n; ++i) {
    run.points[static_cast<std::size_t>(i)].index = i;
    run.points[static_cast<std::size_t>(i)].coordinates = coordinates[static_cast<std::size_t>(i)];
  }
  const std::vector<std::string> errors = RunTasks(
      n, options.threads,
      [&](long i) {
        BoundaryPoint& p = run.points[static_cast<std::size_t>(i)];
        SearchRoot(s, b.spin, {}, &p);
        if (!options.quiet) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          std::cerr << s.name << ": point " << i << " (" << describe(p.coordinates) << "): "
                    << ToString(p.root.status);
          if (p.root.HasRoot()) std::cerr << ", omega_crit = " << p.root.root << " deg/s";
          std::cerr << " after " << p.root.evaluations << " spins, " << p.simulations
                    << " simulations (" << Seconds(start) << " s)\n";
        }
      });
  for (long i = 0; i < n; ++i) {
    run.points[static_cast<std::size_t>(i)].error = errors[static_cast<std::size_t>(i)];
  }

  // 2. Independent check of every root (and correction after a counterexample). Each check reads
  // only the neighbours' first-pass results, gathered before any check runs: thread-count
  // independent.
  std::vector<std::vector<std::vector<double>>> neighbour_worst(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    neighbour_worst[static_cast<std::size_t>(i)] =
        NeighbourWorstPoints(b, run.points, run.points[static_cast<std::size_t>(i)].coordinates, i);
  }
  std::vector<long> before(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) before[static_cast<std::size_t>(i)] = run.points[static_cast<std::size_t>(i)].simulations;
  const std::vector<std::string> check_errors = RunTasks(
      n, options.threads,
      [&](long i) {
        BoundaryPoint& p = run.points[static_cast<std::size_t>(i)];
        if (!p.HasRoot()) return;
        CheckAndCorrect(s, neighbour_worst[static_cast<std::size_t>(i)], s.seed, &p);
        if (!options.quiet && p.Corrected()) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          std::cerr << s.name << ": point " << i << " corrected: omega_crit "
                    << p.uncorrected_roots.front() << " -> "
                    << (p.HasRoot() ? std::to_string(p.root.root) : std::string(ToString(p.root.status)))
                    << " deg/s (" << Seconds(start) << " s)\n";
        }
      });
  for (long i = 0; i < n; ++i) {
    BoundaryPoint& p = run.points[static_cast<std::size_t>(i)];
    if (p.error.empty()) p.error = check_errors[static_cast<std::size_t>(i)];
    run.check_simulations += p.simulations - before[static_cast<std::size_t>(i)];
    run.simulations += p.simulations;
    if (p.checks.empty()) continue;
    ++run.points_checked;
    if (!p.checks.front().counterexample) ++run.points_passed_first_check;
    if (p.Corrected()) ++run.points_corrected;
    if (!p.Verified()) ++run.points_unresolved;
  }
  if (!options.quiet) {
    std::cerr << s.name << ": independent check: " << run.points_passed_first_check << " of "
              << run.points_checked << " points passed, " << run.points_corrected << " corrected, "
              << run.points_unresolved << " unresolved (" << run.check_simulations
              << " simulations)\n";
  }

  // 3. Fit over the points with a root (censored and failed points are excluded and counted).
  std::vector<std::vector<double>> z;
  std::vector<double> omega;
  long censored = 0, failed = 0, below_branch = 0;
  for (const BoundaryPoint& p : run.points) {
    if (p.HasRoot() && p.root.root < b.fit.exclude_below_deg_s) {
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
  const SurfaceModelSpec model = b.SurfaceModel(s.simulation);
  FitSettings fs;
  fs.loss = b.fit.loss;
  fs.loss_scale = b.fit.loss_scale;
  fs.cv_folds = b.fit.cv_folds;
  fs.seed = s.seed;
  run.fit_message = std::to_string(z.size()) + " points with a root; " + std::to_string(censored) +
                    " censored and " + std::to_string(failed) + " failed points excluded";
  if (b.fit.exclude_below_deg_s > 0.0) {
    run.fit_message += "; " + std::to_string(below_branch) + " points with omega_crit below " +
                       std::to_string(b.fit.exclude_below_deg_s) +
                       " deg/s (exclude_below_deg_s) reported but not fitted";
  }
  if (static_cast<int>(z.size()) < model.CoefficientCount()) {
    run.fit_message += "; too few to determine " + std::to_string(model.CoefficientCount()) +
                       " coefficients: no fit";
  } else {
    try {
      run.fit = FitSurface(model, z, omega, fs);
    } catch (const std::exception& e) {
      run.fit_message += std::string("; fit failed: ") + e.what();
    }
  }
  if (run.fit) {
    run.fit_box_min = run.fit_box_max = z.front();
    for (const std::vector<double>& zi : z) {
      for (std::size_t j = 0; j < zi.size(); ++j) {
        run.fit_box_min[j] = std::min(run.fit_box_min[j], zi[j]);
        run.fit_box_max[j] = std::max(run.fit_box_max[j], zi[j]);
      }
    }
  }
  if (!options.quiet) std::cerr << s.name << ": fit: " << run.fit_message << "\n";

  // 4. Verification on both sides of the fitted surface, by the independent search warm-started
  // from the worst points of the boundary points nearest z_v.
  const long nv = b.verification.points;
  if (!run.fit) {
    run.verification_message = "no fit: nothing to verify";
  } else if (nv > 0) {
    // Where the check means something: inside the box spanned by the points the surface was
    // fitted to (no extrapolation into censored corners), and where the fitted spin is at least
    // min_spin (a ±3% band narrower than the points' root tolerance tests the root finder, not the
    // surface). Candidates are drawn by Philox (seed, v) until nv are accepted or 50·nv were tried.
    const std::vector<double>& lo = run.fit_box_min;
    const std::vector<double>& hi = run.fit_box_max;
    long drawn = 0, accepted = 0, low_spin = 0;
    for (long v = 0; accepted < nv && v < 50 * nv; ++v, ++drawn) {
      std::vector<double> zv;
      for (std::size_t j = 0; j < b.coordinates.size(); ++j) {
        const double u = analysis::PhiloxUniform(s.seed, static_cast<std::uint64_t>(v),
                                                 static_cast<std::uint32_t>(j), kVerificationStream);
        zv.push_back(lo[j] + u * (hi[j] - lo[j]));
      }
      const double w = PredictSurface(model, run.fit->coefficients, zv);
      if (!std::isfinite(w) || w < std::max(b.verification.min_spin_deg_s, 1e-9)) {
        ++low_spin;
        continue;
      }
      ++accepted;
      for (int side = 0; side < 2; ++side) {
        VerificationCase c;
        c.index = v;
        c.coordinates = zv;
        c.omega_fit = w;
        c.expected_saturated = side == 1;
        c.spin_deg_s = w * (side == 1 ? b.verification.outside_factor : b.verification.inside_factor);
        run.verification.push_back(c);
      }
    }
    run.verification_drawn = drawn;
    run.verification_skipped_low_spin = low_spin;
    std::string box;
    for (std::size_t j = 0; j < b.coordinates.size(); ++j) {
      box += (j ? ", " : "") + b.coordinates[j].name + " in [" + std::to_string(lo[j]) + ", " +
             std::to_string(hi[j]) + "]";
    }
    run.verification_message = std::to_string(drawn) + " candidates drawn in the fitted points' box (" +
                               box + "); " + std::to_string(low_spin) +
                               " skipped (fitted spin undefined or below min_spin_deg_s = " +
                               std::to_string(b.verification.min_spin_deg_s) + "); ";
    const std::vector<std::string> verrors = RunTasks(
        static_cast<long>(run.verification.size()), options.threads, [&](long k) {
          VerificationCase& c = run.verification[static_cast<std::size_t>(k)];
          if (!std::isfinite(c.spin_deg_s) || c.spin_deg_s <= 0.0) {
            c.error = "the fitted surface is undefined or not positive here";
            return;
          }
          c.outcome = IndependentWorstCaseAtSpin(
              s, c.coordinates, c.spin_deg_s, NeighbourWorstPoints(b, run.points, c.coordinates),
              StreamSeed(s.seed, kSurfaceCheckStream, static_cast<std::uint64_t>(k)));
          c.correct = c.outcome.saturated == c.expected_saturated;
        });
    long correct = 0, ran = 0;
    for (std::size_t k = 0; k < run.verification.size(); ++k) {
      VerificationCase& c = run.verification[k];
      if (c.error.empty()) c.error = verrors[k];
      run.simulations += c.outcome.simulations;
      if (c.error.empty()) {
        ++ran;
        correct += c.correct;
      }
    }
    run.verification_message += std::to_string(correct) + " of " + std::to_string(ran) +
                                " verification runs classified correctly";
    if (!options.quiet) std::cerr << s.name << ": verification: " << run.verification_message << "\n";
  } else {
    run.verification_message = "no verification points requested";
  }
  run.wall_time = Seconds(start);
  return run;
}

}  // namespace tumbledock::boundary
