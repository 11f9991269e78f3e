#pragma once
/// The boundary study's run (kind "boundary"): for each point z of the design, the critical spin
/// ω_crit(z) at which the worst-case peak demanded wheel momentum reaches H_max, a Ceres fit of
/// ω_crit over z, and a verification by simulation on both sides of the fitted surface.
///
///   f_z(ω) = max over the search set of peak_demanded(ω, z, ·) − H_max      [N·m·s]
///
/// (search::FindWorstCase with debris_spin_deg_s and the coordinates fixed; the envelope lifted,
/// so "f ≥ 0" is "some member of the set saturates"). Runs stop once |h_w| > H_max·(1 + ε) and,
/// by default, the inner search stops at its first saturating run: only the sign of f matters
/// for a root, and the root finder (boundary/root_finder.h) tolerates the step-like f this gives.
/// A point with no sign change in the spin range is censored (status below_range / above_range),
/// reported, and left out of the fit.
///
/// Inner search: the study's optimiser, warm-started at each spin from the worst points found at
/// the point's earlier spins (and from any counterexample, below), so the worst direction found
/// once is tried at every later spin.
///
/// Independent check of every point with a root (docs/boundary.md §3): at ω_v = inside_factor·
/// ω_crit a second search that shares no starting point with the inner one — a shifted Sobol
/// sample under a seed of its own, the worst points of the neighbouring boundary points, BOBYQA
/// polishes from its best — looks for a saturating member of the set. One found is a
/// counterexample (ω_crit is too high): the root is searched again below ω_v with it as a warm
/// start, and checked again (at most max_corrections times). A point whose last check still finds
/// one is reported unresolved, its ω_crit an upper bound only.
///
/// Verification of the fit: `points` coordinates z_v drawn by Philox (seed, v) uniformly in the box
/// spanned by the fitted points, skipping (and counting) those whose fitted spin is below
/// min_spin_deg_s; at ω_in = inside_factor·ω_fit(z_v) the independent search must find no
/// saturation, at ω_out = outside_factor·ω_fit(z_v) it must find one; correct_fraction = correct /
/// cases run. Refinement: a verification point with a misclassified run becomes a boundary point
/// (searched from the saturating member an inside run found, checked), the surface is fitted
/// again and verified on freshly drawn points, at most refinement_rounds times; the report's
/// verification is the last round's, earlier rounds are listed.
///
/// Parallelism and determinism: boundary points (and verification cases) run on `threads`
/// OpenMP threads, each with a single-threaded inner search seeded by the study seed; results go
/// to per-point slots, so they are identical for any thread count.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "boundary/root_finder.h"
#include "boundary/surface_fit.h"
#include "boundary/boundary_settings.h"
#include "engine/progress.h"

namespace tumbledock::boundary {

/// The worst case at one spin magnitude (one value of f).
struct SpinEvaluation {
  double spin_deg_s = 0.0;
  double worst_peak = 0.0;      ///< peak demanded wheel momentum of the worst case [N·m·s]
  bool saturated = false;       ///< worst_peak > H_max
  long simulations = 0;
  nlohmann::json worst_parameters;
  std::string stop_reason;
  std::vector<double> worst_x;  ///< the worst point in the search's coordinates
  /// Phase of the first saturating evaluation: "warm_start", "screening", "global", "local"
  /// ("" when none saturated).
  std::string saturated_by;
};

/// One independent check of a boundary point (see above).
struct PointCheck {
  double spin_deg_s = 0.0;       ///< inside_factor·ω_crit [deg/s]
  SpinEvaluation outcome;        ///< the independent search at that spin
  bool counterexample = false;   ///< it found a saturating member: ω_crit was too high
};

struct BoundaryPoint {
  long index = 0;
  std::vector<double> coordinates;
  RootResult root;              ///< along the spin [deg/s]; f in N·m·s
  std::vector<SpinEvaluation> evaluations;
  long simulations = 0;
  std::string error;            ///< an exception's message (the point then has no root)
  std::vector<PointCheck> checks;          ///< independent checks, in order
  std::vector<double> uncorrected_roots;   ///< ω_crit before each correction [deg/s]
  int round = 0;                ///< 0: a point of the design; r: added by refinement round r
  bool HasRoot() const { return error.empty() && root.HasRoot(); }
  bool Corrected() const { return !uncorrected_roots.empty(); }
  /// Checked, and the last check found no counterexample.
  bool Verified() const { return !checks.empty() && !checks.back().counterexample; }
};

struct VerificationCase {
  long index = 0;               ///< verification point v
  std::vector<double> coordinates;
  double omega_fit = 0.0;       ///< [deg/s]
  double spin_deg_s = 0.0;      ///< factor·ω_fit
  bool expected_saturated = false;
  SpinEvaluation outcome;
  bool correct = false;
  std::string error;
};

/// One verification of a fitted surface (round 0: the design's fit; round r: the fit after
/// refinement round r added points where round r − 1 failed).
struct VerificationRound {
  int round = 0;
  std::vector<VerificationCase> cases;
  std::string message;
  long drawn = 0;             ///< candidate coordinates drawn
  long skipped_low_spin = 0;  ///< of them, fitted spin undefined or < min_spin
  long ran = 0;               ///< runs without an error
  long correct = 0;           ///< of them, classified as the surface says
  long points_added = 0;      ///< boundary points this round's failures added (0: the last)
  int fitted_points = 0;      ///< of the fit it tested
  double fit_rms = 0.0;       ///< [deg/s]
  std::optional<double> fit_cv_rms;
  double CorrectFraction() const;  ///< correct / ran; NaN when nothing ran
};

struct BoundaryRun {
  std::vector<BoundaryPoint> points;
  std::optional<SurfaceFit> fit;
  std::string fit_message;      ///< why there is no fit, or what was excluded
  /// The box spanned by the fitted points (per coordinate): where the surface is an interpolation.
  /// Verification draws inside it; the figures draw the fit only inside it.
  std::vector<double> fit_box_min, fit_box_max;
  bool InFitBox(const std::vector<double>& z) const;
  /// Every verification round in order; the last one verifies the reported fit.
  std::vector<VerificationRound> verification_rounds;
  const VerificationRound& Verification() const { return verification_rounds.back(); }
  long points_checked = 0;       ///< points with a root that were checked independently
  long points_passed_first_check = 0;  ///< of them, no counterexample at the first check
  long points_corrected = 0;     ///< roots searched again after a counterexample
  long points_unresolved = 0;    ///< still a counterexample after max_corrections
  long check_simulations = 0;    ///< simulations of the checks and corrections
  long simulations = 0;
  double wall_time = 0.0;       ///< [s]
  double physical_bound_deg_s = 0.0;  ///< H_max/λ_max(I_C) [deg/s]
};

struct BoundaryOptions {
  int threads = 1;
  engine::ProgressObserver progress;  ///< each point, fit and verification as a note (empty: quiet)
};

/// The most simulations RunBoundaryStudy makes: the planned points and the refinement rounds'
/// (one point per verification point at most), each of PointSimulationCeiling
/// (boundary/point_search.h), and every round's two verification cases per verification point.
long BoundarySimulationCeiling(const BoundaryJob& job);

/// Runs the study (kind boundary). Throws only for bugs; numerical outcomes are statuses.
BoundaryRun RunBoundaryStudy(const BoundaryJob& job, const BoundaryOptions& options);

/// The worst case at spin ω [deg/s] for coordinates z by the study's inner search, evaluating the
/// points `warm` (search coordinates) first (one evaluation of f; single-threaded).
SpinEvaluation WorstCaseAtSpin(const BoundaryJob& job, const std::vector<double>& z,
                               double spin_deg_s, const std::vector<std::vector<double>>& warm = {});

/// The independent search at spin ω for coordinates z (see above): the points `warm` first, then
/// verification.independent_samples shifted-Sobol points keyed by `seed`, then independent_polishes
/// BOBYQA polishes; it stops at its first saturating run. Single-threaded.
SpinEvaluation IndependentWorstCaseAtSpin(const BoundaryJob& job, const std::vector<double>& z,
                                          double spin_deg_s,
                                          const std::vector<std::vector<double>>& warm,
                                          std::uint64_t seed);

}  // namespace tumbledock::boundary
