#pragma once
/// The settings of the searches (kinds "worstcase", "design", "sizing", and the boundary's inner
/// search): the uncertain set, the optimiser, the design and sizing settings. Plain structs with
/// their defaults; study/ binds a study's `search` section to them.
///
/// The uncertain set is a list of case parameters (scenario/case_parameters.h), each either
/// searched within bounds or fixed:
///   scalar     {"min": a, "max": b}  searched in [a, b] (a = b: fixed), or {"value": v}
///   direction  {"range": "sphere"}   anywhere on the unit sphere, or {"value": [x, y, z]}
///   vector     {"min": [..3], "max": [..3]} a box per component (initial offsets), or {"value"}
/// Units are those of the parameter's name (deg/s, mm, m, m/s, N·m·s).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/case_parameters.h"

namespace tumbledock::search {

/// A parameter's shape (scalar, direction, vector) is the catalogue's.
using SearchShape = scenario::ParameterShape;

/// One parameter of the uncertain set: searched (lower < upper, or a direction on the sphere)
/// or fixed (`fixed` holds its value).
struct SearchParameter {
  std::string name;                  ///< a case parameter name (its unit in the name)
  SearchShape shape = SearchShape::kScalar;
  std::vector<double> lower;         ///< scalar/vector: per component (size 1 or 3)
  std::vector<double> upper;         ///< scalar/vector: per component (≥ lower)
  std::vector<double> fixed;         ///< non-empty: the fixed value (not searched)
  bool Searched() const;
  /// Search coordinates it adds (scalar 1, vector 3, direction 3: see search/worst_case.h).
  int Dimensions() const;
};

struct UncertainSet {
  std::vector<SearchParameter> parameters;
  int Dimensions() const;
  /// Adds or replaces a parameter fixed at `value` (the boundary study fixes the spin magnitude).
  void Fix(const std::string& name, std::vector<double> value);
  /// Adds or replaces a searched scalar parameter in [lower, upper].
  void SetRange(const std::string& name, double lower, double upper);
  const SearchParameter* Find(const std::string& name) const;
};

/// The NLopt search settings (search/optimiser.h explains each algorithm's role).
struct OptimiserSettings {
  std::string algorithm = "DIRECT_L";   ///< global: DIRECT, DIRECT_L, CRS2, MLSL, ISRES, ESCH
  std::string local_algorithm = "BOBYQA";  ///< polish: BOBYQA, COBYLA, NELDERMEAD, SBPLX, none
  long max_evaluations = 200;           ///< global phase budget (objective evaluations); 0 = none
  /// Screening: points of a shifted Sobol sequence (analysis::ShiftedSobolPoint, keyed by the
  /// seed) evaluated in parallel before the global phase; their best are polish candidates.
  long screening = 0;
  long local_evaluations = 40;          ///< per local polish start
  int local_starts = 2;                 ///< polish starts: the best distinct global points
  double xtol_rel = 1e-4;               ///< relative tolerance on x (both phases)
  double ftol_rel = 1e-6;               ///< relative tolerance on the objective
  double max_time_s = 0.0;              ///< wall-clock limit per phase [s]; 0 = none
  int population = 0;                   ///< CRS2/ISRES/ESCH population; 0 = NLopt's default
  bool random_comparison = true;        ///< also sample the set at random with the same budget
};

/// Evaluations of one search, warm starts aside: screening + global + polish starts × budget.
long SearchBudget(const OptimiserSettings& o);
/// Evaluations per searched coordinate below which a search is refused: DIRECT-L's first sweep
/// alone takes the centre and both ends of every axis (2·D + 1 points), so a budget under 4·D
/// reports little more than those — the centre of the set, not its worst case (issue 12: 13
/// evaluations over 6 coordinates put ω_crit 9–42 % too high).
inline constexpr long kMinSearchEvaluationsPerCoordinate = 4;
/// Below this many per coordinate a search runs but the study is warned (docs/boundary.md, the
/// inner-search measurement: 10·D was the smallest budget that found every counterexample).
inline constexpr long kAdequateSearchEvaluationsPerCoordinate = 10;

/// The weight scales a design may choose, in the order the design takes them (the first varied
/// one is the design curve's axis): each a case parameter (scenario/case_parameters.h).
inline constexpr const char* kDesignVariableNames[] = {
    "attitude_bandwidth_scale", "translation_bandwidth_scale", "R_wheel", "R_thrust"};

/// One weight scale of a design, searched in log10 over [min, max] (min = max: fixed).
struct DesignVariable {
  std::string name;  ///< one of kDesignVariableNames
  double min = 1.0, max = 1.0;
  bool Varied() const { return max > min; }
};

/// design: min over the weight scales of the worst-case peak momentum, subject to every
/// evaluated case capturing within a time limit (search/design.h).
struct DesignSpec {
  /// In kDesignVariableNames order. Default: both bandwidth scales in [1/4, 4] (the weights of
  /// the study, given or automatic, at s = 1).
  std::vector<DesignVariable> variables;
  double capture_time_limit = 600.0;  ///< [s] (the study reader's default: the run's limit)
  /// Objective of a design one of whose cases misses the time limit: worst peak +
  /// penalty·(1 + the fraction of cases that miss) [N·m·s] (the reader's default: H_max, else
  /// this).
  double capture_penalty = 10.0;
  int curve_points = 5;            ///< worst case on a log grid of the first varied variable
  long outer_evaluations = 8;      ///< polish of every varied variable (log10) after the curve
  /// The variable of `name`, or nullptr.
  const DesignVariable* Find(const std::string& name) const;
};

/// sizing: the smallest wheel (H_max, torque) whose worst case captures without saturation.
struct SizingSpec {
  double margin = 1.2;                      ///< recommended = margin × required [-]
  std::vector<double> spin_max_deg_s;       ///< table: largest debris spin values [deg/s]
};

struct SearchSpec {
  UncertainSet uncertain;
  /// A run stops once its demand exceeds this (search/worst_case.h: runaway) [N·m·s]; none:
  /// runaway_factor × H_max.
  std::optional<double> runaway_wheel_momentum;
  double runaway_factor = 10.0;  ///< [-]
  OptimiserSettings optimiser;
  /// Points of the uncertain set evaluated first and polished from (kinds worstcase and sizing):
  /// /search/warm_starts, each a {parameter name: value} object as campaign records give them,
  /// mapped to search coordinates by CoordinatesOf. A feasibility study fills it with its
  /// campaign's worst cases, so its search is never below its sampling.
  std::vector<std::vector<double>> warm_starts;
  DesignSpec design;   ///< kind design only
  SizingSpec sizing;   ///< kind sizing only
};

/// The search coordinates (search/worst_case.h: scalar 1, vector 3, direction 3 as the unit
/// vector itself) of a point given as named parameter values ({"debris_spin_deg_s": 23.2,
/// "misalignment_direction": [x, y, z], ...}: a campaign record's `parameters`). Empty, with the
/// reason in `why`, when the point is not in `set`: a searched parameter is missing, "base" or
/// outside its bounds, a fixed one has another value, or a parameter the set does not know
/// (varied outside the set).
std::vector<double> CoordinatesOf(const UncertainSet& set, const nlohmann::json& parameters,
                                  std::string* why);

}  // namespace tumbledock::search
