#pragma once
/// Boundary studies (kind "boundary", issue 6): where the wheels begin to saturate, as the critical
/// debris spin ω_crit over design/uncertainty coordinates. The `boundary` section read into typed
/// specs; the run itself (root search of worst-case searches, fit, verification) is in
/// boundary/boundary_study.h, one layer up, because it runs the inner worst-case search
/// (search/worst_case.h). The inner search's set and optimiser come from the study's `search`
/// section (the worstcase study's format); the boundary fixes the spin magnitude and the
/// coordinates in it, so what the search section leaves searched (at least the spin direction)
/// is the uncertainty the worst case is taken over.
///
///   "boundary": {
///     "coordinates": {"misalignment_mm": {"min": 0, "max": 15, "points": 4}, ...},
///     "design": "grid" | "sobol" | "lhs",  "points": N (sobol/lhs),
///     "spin_deg_s": {"initial_lower", "initial_upper", "min", "max", "tolerance",
///                    "max_evaluations", "expand_factor"},
///     "stop_margin": ε, "stop_at_first_saturation": true,
///     "fit": {"model": "polynomial" | "tracking_plus_misalignment", "degree",
///             "degrees": {"<coordinate>": max exponent}, "exclude_below_deg_s", "loss", "loss_scale_deg_s", "cv_folds"},
///     "verification": {"points", "inside_factor", "outside_factor", "min_spin_deg_s", "refinement_rounds",
///                      "independent": {"samples", "polishes", "polish_evaluations",
///                                      "max_corrections"}},
///     "reference": {"label", "spin_deg_s"}        (drawn on the acceptable-area plots)
///   }
/// Coordinates: scalar campaign parameters other than the spin magnitude (inertia_ratio,
/// misalignment_mm, R_wheel, R_thrust), each with min < max (the fit scales them to [−1, 1]).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "boundary/root_finder.h"
#include "boundary/surface_fit.h"
#include "scenario/simulation_spec.h"
#include "search/evaluation_cache.h"
#include "search/search_settings.h"

namespace tumbledock::boundary {

struct BoundaryCoordinate {
  std::string name;   ///< a scalar campaign parameter (its unit in the name)
  double min = 0.0;
  double max = 1.0;   ///< > min
  long points = 3;    ///< grid points (grid design)
};

enum class BoundaryDesign { kGrid, kSobol, kLatinHypercube };
const char* ToString(BoundaryDesign design);

struct BoundaryFitSpec {
  SurfaceModelKind model = SurfaceModelKind::kPolynomial;
  int degree = 2;                                  ///< polynomial total degree
  std::vector<int> max_exponents;                  ///< per coordinate (−1: none); fit/degrees
  /// Points with ω_crit below this [deg/s] are reported but not fitted: the boundary jumps (from
  /// ≈5 to ≈1.2 deg/s between 4.5 and 5 mm of misalignment, where the approach impulse alone
  /// nearly fills the wheels), and one smooth surface across a jump fits neither side.
  double exclude_below_deg_s = 0.0;
  LossKind loss = LossKind::kSquared;
  double loss_scale = 1.0;                         ///< robust loss scale [deg/s]
  int cv_folds = 4;                                ///< 0: no cross-validation
};

struct BoundaryVerificationSpec {
  long points = 6;              ///< coordinates drawn (Philox) in the box; 2 runs each
  double inside_factor = 0.97;  ///< spin = factor·ω_fit, expected not to saturate
  double outside_factor = 1.03; ///< expected to saturate
  /// Smallest fitted spin a verification point may have [deg/s]: below it the ±(1 − factor) band
  /// is narrower than the boundary points' own root tolerance, so the check would test the root
  /// finder, not the surface. Default: spin tolerance / (outside_factor − 1).
  double min_spin_deg_s = 0.0;
  /// The independent search (boundary/boundary_study.h): shifted-Sobol points under its own
  /// seed, BOBYQA polishes from its best points and the evaluations of each. The study's
  /// defaults scale with the inner search's coordinates: the check must search at least as hard
  /// per coordinate as an adequate inner search (search/search_settings.h).
  long independent_samples = 0;
  int independent_polishes = 2;
  long independent_polish_evaluations = 0;
  static constexpr long kIndependentSamplesPerCoordinate = 16;
  static constexpr long kPolishEvaluationsPerCoordinate = 10;
  /// Root searches again per point after counterexamples, before the point is unresolved.
  int max_corrections = 2;
  /// Verification rounds that may add boundary points where the previous round misclassified a
  /// run, before the last round's rate is reported (0: verify the design's fit only).
  int refinement_rounds = 2;
};

struct BoundarySpec {
  std::vector<BoundaryCoordinate> coordinates;
  BoundaryDesign design = BoundaryDesign::kGrid;
  long points = 16;  ///< boundary points planned: sobol/lhs; grid: the product of the coordinates'
  /// The root search along the spin magnitude [deg/s] (the study's boundary/spin_deg_s).
  RootSettings spin = {.x_lo = 10.0,
                       .x_hi = 25.0,
                       .x_min = 0.0,
                       .x_max = 60.0,
                       .expand_factor = 1.6,
                       .x_tolerance_abs = 0.1,
                       .max_evaluations = 16};
  double stop_margin = 0.05;            ///< runs stop above H_max·(1 + ε)
  bool stop_at_first_saturation = true; ///< the inner search ends at its first saturating run
  BoundaryFitSpec fit;
  BoundaryVerificationSpec verification;
  double wheel_momentum_max = 1.0;      ///< H_max of the study [N·m·s]
  std::string reference_label = "reference";  ///< legend of the optional reference spin
  std::optional<double> reference_spin_deg_s;
  /// The fit model spec (coordinates, constants from the base simulation).
  SurfaceModelSpec SurfaceModel(const scenario::SimulationSpec& base) const;
  /// Coordinate values of every boundary point (grid: last coordinate fastest; sobol/lhs: the
  /// analysis sampler, uniform over each range, with the study seed).
  std::vector<std::vector<double>> PointCoordinates(std::uint64_t seed) const;
};

/// The coordinate names a boundary study accepts (the catalogue's boundary coordinates).
const std::vector<std::string>& BoundaryCoordinateNames();

/// Everything a boundary run needs: the base simulation, the inner worst-case search (its
/// uncertain set and optimiser; the boundary fixes the spin magnitude and the coordinates in
/// it), the boundary settings and the seed every stream derives from.
struct BoundaryJob {
  std::string name;                       ///< for progress lines
  std::uint64_t seed = 1;
  scenario::SimulationSpec simulation;
  search::SearchSpec search;
  BoundarySpec boundary;
  /// The controller believes each case's true misalignment (scenario/case_parameters.h).
  bool assumed_misalignment_follows_true = true;
  /// Not from the study: the run's restart journal, if any (search/evaluation_cache.h), which
  /// every inner search consults and feeds.
  search::EvaluationCache* cache = nullptr;
};

}  // namespace tumbledock::boundary
