#include "study/boundary_spec.h"

#include <algorithm>
#include <cmath>

#include "core/input_limits.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

using boundary::BoundaryCoordinate;
using boundary::BoundaryDesign;
using boundary::BoundarySpec;
using scenario::SimulationSpec;
using search::SearchSpec;

std::string Known() {
  std::string s;
  for (const std::string& name : boundary::BoundaryCoordinateNames()) {
    s += (s.empty() ? "" : ", ") + name;
  }
  return s;
}

/// The points of a grid design (the product of its coordinates' points), refused above
/// kMaxBoundaryPoints at /boundary/coordinates: multiplied as doubles, since four coordinates of
/// 1000 points (10¹² points) grew to 3.6 GB before the allocation failed.
long CheckedGridPoints(StudyReader& r, const std::vector<BoundaryCoordinate>& coordinates) {
  double points = 1.0;
  std::string product;
  for (const BoundaryCoordinate& c : coordinates) {
    points *= static_cast<double>(c.points);
    product += (product.empty() ? "" : " × ") + std::to_string(c.points) + " " + c.name;
  }
  if (points > static_cast<double>(kMaxBoundaryPoints)) {
    r.AddIssue("/boundary/coordinates",
               "the grid has " + ShowCount(points) + " points (" + product +
                   "), more than the limit of " + ShowCount(static_cast<double>(kMaxBoundaryPoints)) +
                   " boundary points; use fewer points per coordinate");
    return 1;
  }
  return static_cast<long>(points);
}

}  // namespace

boundary::BoundarySpec ReadBoundarySpec(StudyReader& r, const SimulationSpec& base,
                              const SearchSpec& inner) {
  const BoundarySpec defaults;  // the fallbacks below (boundary/boundary_settings.h)
  BoundarySpec b;
  if (!r.Has("/boundary")) {
    r.AddIssue("/boundary", "a boundary study needs a boundary section (coordinates, spin range)");
    return b;
  }
  if (base.plant.limits.wheel_momentum) {
    b.wheel_momentum_max = *base.plant.limits.wheel_momentum;
  } else {
    r.AddIssue("/actuators/wheel_momentum_max_Nms",
               "a boundary study needs the wheel momentum limit H_max whose boundary it finds");
  }

  // Coordinates.
  const json& section = r.document().at(json::json_pointer("/boundary"));
  const std::string design =
      r.Choice("/boundary/design", ToString(defaults.design), {"grid", "sobol", "lhs"});
  b.design = design == "sobol" ? BoundaryDesign::kSobol
             : design == "lhs" ? BoundaryDesign::kLatinHypercube
                               : BoundaryDesign::kGrid;
  if (!section.contains("coordinates") || !section["coordinates"].is_object() ||
      section["coordinates"].empty()) {
    r.AddIssue("/boundary/coordinates", "needs at least one coordinate; known: " + Known());
  } else {
    for (const auto& [name, value] : section["coordinates"].items()) {
      const std::string at = "/boundary/coordinates/" + name;
      const scenario::CaseParameterInfo* info = scenario::FindCaseParameter(name);
      if (info == nullptr || !info->boundary_coordinate) {
        r.AddIssue(at, name == "debris_spin_deg_s"
                           ? "the spin magnitude is what the boundary solves for (boundary/spin_deg_s)"
                           : "not a boundary coordinate; known: " + Known());
        continue;
      }
      BoundaryCoordinate c;
      c.name = name;
      c.min = r.RequiredNumber(at + "/min", BoundsOf(info->range));
      c.max = r.RequiredNumber(at + "/max", BoundsOf(info->range));
      if (!(c.max > c.min)) {
        r.AddIssue(at + "/max", "empty range: max = " + std::to_string(c.max) +
                                    " must be above min = " + std::to_string(c.min));
      }
      if (b.design == BoundaryDesign::kGrid) {
        c.points = r.Integer(at + "/points", c.points, Bounds{1.0, std::nullopt, 1000.0});
      } else if (r.Has(at + "/points")) {
        r.AddIssue(at + "/points", "per-coordinate points belong to the grid design; a " + design +
                                       " design takes boundary/points");
      }
      b.coordinates.push_back(c);
    }
  }
  if (b.design == BoundaryDesign::kGrid) {
    if (r.Has("/boundary/points")) {
      r.AddIssue("/boundary/points", "a grid's points are the product of its coordinates' points");
    }
    b.points = CheckedGridPoints(r, b.coordinates);
  } else {
    b.points = r.Integer("/boundary/points", defaults.points,
                         Bounds{1.0, std::nullopt, static_cast<double>(kMaxBoundaryPoints)});
  }

  // Root finder along the spin magnitude [deg/s].
  const std::string s = "/boundary/spin_deg_s";
  const boundary::RootSettings& spin = defaults.spin;
  b.spin.x_min = r.Number(s + "/min", spin.x_min, Bounds::NonNegative());
  b.spin.x_max = r.Number(s + "/max", spin.x_max, Bounds::Positive());
  b.spin.x_lo = r.Number(s + "/initial_lower", spin.x_lo, Bounds::NonNegative());
  b.spin.x_hi = r.Number(s + "/initial_upper", spin.x_hi, Bounds::Positive());
  b.spin.x_tolerance_abs = r.Number(s + "/tolerance", spin.x_tolerance_abs, Bounds::Positive());
  b.spin.max_evaluations = r.SmallInteger(s + "/max_evaluations", spin.max_evaluations,
                                          Bounds{2.0, std::nullopt, 1000.0});
  b.spin.expand_factor =
      r.Number(s + "/expand_factor", spin.expand_factor, Bounds{std::nullopt, 1.0, 100.0});
  if (!(b.spin.x_min <= b.spin.x_lo && b.spin.x_lo < b.spin.x_hi && b.spin.x_hi <= b.spin.x_max)) {
    r.AddIssue(s, "needs min <= initial_lower < initial_upper <= max [deg/s]");
  }
  b.stop_margin = r.Number("/boundary/stop_margin", defaults.stop_margin, Bounds::NonNegative());
  b.stop_at_first_saturation =
      r.Boolean("/boundary/stop_at_first_saturation", defaults.stop_at_first_saturation);

  // Fit.
  const std::string model = r.Choice("/boundary/fit/model", ToString(defaults.fit.model),
                                     {"polynomial", "tracking_plus_misalignment"});
  b.fit.model = model == "polynomial" ? boundary::SurfaceModelKind::kPolynomial
                                      : boundary::SurfaceModelKind::kTrackingPlusMisalignment;
  if (b.fit.model == boundary::SurfaceModelKind::kPolynomial) {
    // Read (and so recorded in the resolved study) only for the polynomial: the resolved study
    // of a physical-model fit must load again.
    b.fit.degree = r.SmallInteger("/boundary/fit/degree", defaults.fit.degree,
                                  Bounds::Closed(0, boundary::kMaxPolynomialDegree));
  } else if (r.Has("/boundary/fit/degree")) {
    r.AddIssue("/boundary/fit/degree", "only the polynomial model has a degree");
  }
  if (r.Has("/boundary/fit/degrees")) {
    // Polynomial: a cap on each coordinate's exponent. Physical model: the degree of the
    // polynomial in a coordinate that modulates a and b (d itself enters through the model).
    const bool polynomial = b.fit.model == boundary::SurfaceModelKind::kPolynomial;
    b.fit.max_exponents.assign(b.coordinates.size(), -1);
    for (std::size_t j = 0; j < b.coordinates.size(); ++j) {
      const std::string at = "/boundary/fit/degrees/" + b.coordinates[j].name;
      if (!r.Has(at)) continue;
      if (!polynomial && b.coordinates[j].name == "misalignment_mm") {
        r.AddIssue(at, "the misalignment enters the tracking_plus_misalignment model through its "
                       "closed form; only the other coordinates have a modulation degree");
        continue;
      }
      const double max_degree = polynomial ? boundary::kMaxPolynomialDegree
                                           : boundary::kMaxModulationDegree;
      b.fit.max_exponents[j] = r.SmallInteger(at, 0, Bounds{0.0, std::nullopt, max_degree});
    }
    const json& degrees = section.at("fit").at("degrees");
    for (auto it = degrees.begin(); degrees.is_object() && it != degrees.end(); ++it) {
      const std::string key = it.key();
      if (std::none_of(b.coordinates.begin(), b.coordinates.end(),
                       [&](const BoundaryCoordinate& c) { return c.name == key; })) {
        r.AddIssue("/boundary/fit/degrees/" + key, "not a coordinate of this boundary study");
      }
    }
  }
  b.fit.exclude_below_deg_s = r.Number("/boundary/fit/exclude_below_deg_s",
                                       defaults.fit.exclude_below_deg_s, Bounds::NonNegative());
  const std::string loss = r.Choice("/boundary/fit/loss", ToString(defaults.fit.loss),
                                    {"squared", "huber", "cauchy"});
  b.fit.loss = loss == "huber"    ? boundary::LossKind::kHuber
               : loss == "cauchy" ? boundary::LossKind::kCauchy
                                  : boundary::LossKind::kSquared;
  b.fit.loss_scale =
      r.Number("/boundary/fit/loss_scale_deg_s", defaults.fit.loss_scale, Bounds::Positive());
  b.fit.cv_folds = r.SmallInteger("/boundary/fit/cv_folds", defaults.fit.cv_folds,
                                  Bounds{0.0, std::nullopt, 1000.0});
  if (b.fit.cv_folds == 1) r.AddIssue("/boundary/fit/cv_folds", "k-fold needs k >= 2 (0: none)");
  if (!r.HasIssues()) {
    const boundary::SurfaceModelSpec m = b.SurfaceModel(base);
    const long coefficients = m.CoefficientCount();
    if (b.points < coefficients) {
      r.AddIssue(b.fit.model == boundary::SurfaceModelKind::kPolynomial ? "/boundary/fit/degree"
                                                                        : "/boundary/fit/model",
                 std::to_string(b.points) + " boundary points cannot determine the " +
                     std::to_string(coefficients) + " coefficients of the " + model +
                     " model; add points or lower the degree");
    }
  }

  // Verification.
  const std::string v = "/boundary/verification";
  const boundary::BoundaryVerificationSpec& check = defaults.verification;
  b.verification.points = r.Integer(v + "/points", check.points, Bounds{0.0, std::nullopt, 100000.0});
  b.verification.inside_factor =
      r.Number(v + "/inside_factor", check.inside_factor, Bounds{std::nullopt, 0.0, 1.0});
  b.verification.outside_factor =
      r.Number(v + "/outside_factor", check.outside_factor, Bounds{1.0, std::nullopt, 10.0});
  b.verification.min_spin_deg_s =
      r.Number(v + "/min_spin_deg_s",
               b.verification.outside_factor > 1.0
                   ? b.spin.x_tolerance_abs / (b.verification.outside_factor - 1.0)
                   : 0.0,
               Bounds::NonNegative());
  b.verification.refinement_rounds = r.SmallInteger(
      v + "/refinement_rounds", check.refinement_rounds, Bounds{0.0, std::nullopt, 10.0});
  {
    // Defaults scale with the inner search's dimension: the check must search at least as hard
    // per coordinate as an adequate inner search (search/search_settings.h).
    const long dims = std::max(1, inner.uncertain.Dimensions());
    const std::string at = v + "/independent";
    b.verification.independent_samples =
        r.Integer(at + "/samples", check.kIndependentSamplesPerCoordinate * dims,
                  Bounds{0.0, std::nullopt, 1.0e6});
    b.verification.independent_polishes = r.SmallInteger(
        at + "/polishes", check.independent_polishes, Bounds{0.0, std::nullopt, 100.0});
    b.verification.independent_polish_evaluations =
        r.Integer(at + "/polish_evaluations", check.kPolishEvaluationsPerCoordinate * dims,
                  Bounds{0.0, std::nullopt, 1.0e6});
    b.verification.max_corrections = r.SmallInteger(
        at + "/max_corrections", check.max_corrections, Bounds{0.0, std::nullopt, 20.0});
    if (b.verification.independent_samples == 0 && b.verification.independent_polishes == 0) {
      r.AddIssue(at, "the independent search needs samples or polishes");
    }
  }
  if (b.verification.inside_factor >= 1.0) {
    r.AddIssue(v + "/inside_factor", "must be below 1 (a spin just inside the surface)");
  }
  if (b.verification.outside_factor <= 1.0) {
    r.AddIssue(v + "/outside_factor", "must be above 1 (a spin just outside the surface)");
  }

  if (r.Has("/boundary/reference")) {
    b.reference_label = r.String("/boundary/reference/label", defaults.reference_label);
    b.reference_spin_deg_s = r.RequiredNumber("/boundary/reference/spin_deg_s", Bounds::Positive());
  }

  // The inner worst-case search: the study's search section, with the spin magnitude and the
  // coordinates fixed per evaluation (they must not be searched there too).
  for (const search::SearchParameter& p : inner.uncertain.parameters) {
    const bool clash = p.name == "debris_spin_deg_s" ||
                       std::any_of(b.coordinates.begin(), b.coordinates.end(),
                                   [&](const BoundaryCoordinate& c) { return c.name == p.name; });
    if (clash) {
      r.AddIssue("/search/uncertain/" + p.name,
                 "fixed by the boundary study at each point (spin magnitude or a coordinate); "
                 "remove it from the search set");
    }
  }
  return b;
}

}  // namespace tumbledock::study
