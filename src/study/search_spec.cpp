#include "study/search_spec.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_limits.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

using search::DesignSpec;
using search::OptimiserSettings;
using search::SearchParameter;
using search::SearchShape;
using search::SearchSpec;
using search::SizingSpec;

SearchShape ShapeOf(const std::string& name) {
  const scenario::CaseParameterInfo* info = scenario::FindCaseParameter(name);
  return info != nullptr ? info->shape : SearchShape::kScalar;
}

/// Bounds a scalar parameter's values must respect (the catalogue's).
Bounds ScalarBounds(const std::string& name) {
  const scenario::CaseParameterInfo* info = scenario::FindCaseParameter(name);
  return info != nullptr ? BoundsOf(info->range) : Bounds{};
}

std::string Str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

SearchParameter ReadParameter(StudyReader& r, const std::string& name) {
  const std::string at = "/search/uncertain/" + name;
  SearchParameter p;
  p.name = name;
  p.shape = ShapeOf(name);
  const bool has_value = r.Has(at + "/value");
  if (has_value && (r.Has(at + "/min") || r.Has(at + "/max") || r.Has(at + "/range"))) {
    r.AddIssue(at, "give either value (fixed) or its range, not both");
  }
  switch (p.shape) {
    case SearchShape::kScalar: {
      if (r.Has(at + "/range")) r.AddIssue(at + "/range", "only a direction has a range \"sphere\"");
      const Bounds b = ScalarBounds(name);
      if (has_value) {
        p.fixed = {r.RequiredNumber(at + "/value", b)};
      } else {
        const double lo = r.RequiredNumber(at + "/min", b);
        const double hi = r.RequiredNumber(at + "/max", b);
        if (lo > hi) {
          r.AddIssue(at + "/min", "lower bound " + Str(lo) + " is above the upper bound " + Str(hi) +
                                      "; swap them");
        }
        if (lo == hi) p.fixed = {lo};
        p.lower = {lo};
        p.upper = {hi};
      }
      break;
    }
    case SearchShape::kDirection: {
      if (has_value) {
        const Vector3d v = r.Vector3(at + "/value", Vector3d::UnitZ());
        if (v.norm() == 0.0) r.AddIssue(at + "/value", "a direction cannot be the zero vector");
        p.fixed = {v.x(), v.y(), v.z()};
      } else {
        r.Choice(at + "/range", "sphere", {"sphere"});
        if (r.Has(at + "/min") || r.Has(at + "/max")) {
          r.AddIssue(at, "a direction is searched over the whole sphere (range \"sphere\") or fixed (value)");
        }
      }
      break;
    }
    case SearchShape::kVector: {
      if (has_value) {
        const Vector3d v = r.Vector3(at + "/value", Vector3d::Zero());
        p.fixed = {v.x(), v.y(), v.z()};
      } else {
        if (!r.Has(at + "/min")) r.AddIssue(at + "/min", "missing: the lower corner of the box");
        if (!r.Has(at + "/max")) r.AddIssue(at + "/max", "missing: the upper corner of the box");
        const Vector3d lo = r.Vector3(at + "/min", Vector3d::Zero());
        const Vector3d hi = r.Vector3(at + "/max", Vector3d::Zero());
        for (int k = 0; k < 3; ++k) {
          if (lo(k) > hi(k)) {
            r.AddIssue(at + "/min/" + std::to_string(k),
                       "lower bound " + Str(lo(k)) + " is above the upper bound " + Str(hi(k)));
          }
        }
        p.lower = {lo.x(), lo.y(), lo.z()};
        p.upper = {hi.x(), hi.y(), hi.z()};
        if (lo == hi) p.fixed = p.lower;
      }
      break;
    }
  }
  return p;
}

OptimiserSettings ReadOptimiser(StudyReader& r, const std::string& at, OptimiserSettings o) {
  o.algorithm = r.Choice(at + "/algorithm", o.algorithm,
                         {"DIRECT", "DIRECT_L", "CRS2", "MLSL", "ISRES", "ESCH"});
  o.local_algorithm = r.Choice(at + "/local_algorithm", o.local_algorithm,
                               {"BOBYQA", "COBYLA", "NELDERMEAD", "SBPLX", "none"});
  o.max_evaluations = r.Integer(at + "/max_evaluations", o.max_evaluations,
                                Bounds{0.0, std::nullopt, 1.0e7});
  o.screening = r.Integer(at + "/screening", o.screening, Bounds{0.0, std::nullopt, 1.0e7});
  if (o.max_evaluations + o.screening == 0) {
    r.AddIssue(at + "/max_evaluations", "with no screening, the global phase needs at least one evaluation");
  }
  o.local_evaluations = r.Integer(at + "/local_evaluations", o.local_evaluations,
                                  Bounds{0.0, std::nullopt, 1.0e7});
  o.local_starts = r.SmallInteger(at + "/local_starts", o.local_starts,
                                  Bounds{0.0, std::nullopt, 1000.0});
  o.xtol_rel = r.Number(at + "/xtol_rel", o.xtol_rel, Bounds::NonNegative());
  o.ftol_rel = r.Number(at + "/ftol_rel", o.ftol_rel, Bounds::NonNegative());
  o.max_time_s = r.Number(at + "/max_time_s", o.max_time_s, Bounds::NonNegative());
  o.population = r.SmallInteger(at + "/population", o.population,
                                Bounds{0.0, std::nullopt, 1.0e6});
  o.random_comparison = r.Boolean(at + "/random_comparison", o.random_comparison);
  if (o.algorithm == "MLSL" && o.local_algorithm == "none") {
    r.AddIssue(at + "/local_algorithm", "MLSL needs a local algorithm");
  }
  // Every evaluation stays in the search's history and the screening sample is drawn at once.
  if (const long budget = SearchBudget(o); budget > kMaxSearchEvaluations) {
    r.AddIssue(at, std::to_string(budget) + " evaluations (screening + max_evaluations + " +
                       "local_starts × local_evaluations), more than the limit of " +
                       std::to_string(kMaxSearchEvaluations) + " evaluations of one search");
  }
  return o;
}

/// The design's weight scales: those /search/design names, in kDesignVariableNames order; none
/// named: both bandwidth scales over [1/4, 4], written into the resolved study.
void ReadDesignVariables(StudyReader& r, const std::string& at, DesignSpec* d) {
  constexpr double kDefaultScaleMin = 0.25, kDefaultScaleMax = 4.0;
  for (const char* name : search::kDesignVariableNames) {
    const std::string path = at + "/" + name;
    if (!r.Has(path)) continue;
    search::DesignVariable v;
    v.name = name;
    v.min = r.RequiredNumber(path + "/min", Bounds::Positive());
    v.max = r.RequiredNumber(path + "/max", Bounds::Positive());
    if (v.min > v.max) {
      r.AddIssue(path + "/min",
                 "lower bound " + Str(v.min) + " is above the upper bound " + Str(v.max));
    }
    d->variables.push_back(v);
  }
  // A bandwidth scale sets R̃ (R_F) through the loop's speed: choosing R_wheel (R_thrust) as well
  // would overwrite what the scale chose.
  for (const auto& [scale, weight] : {std::pair{"attitude_bandwidth_scale", "R_wheel"},
                                      std::pair{"translation_bandwidth_scale", "R_thrust"}}) {
    if (d->Find(scale) != nullptr && d->Find(weight) != nullptr) {
      r.AddIssue(at + "/" + weight, std::string(scale) + " and " + weight + " would both choose " +
                                        weight + ": give one of them");
    }
  }
  if (d->variables.empty()) {
    for (const char* name : {"attitude_bandwidth_scale", "translation_bandwidth_scale"}) {
      d->variables.push_back({name, kDefaultScaleMin, kDefaultScaleMax});
      r.resolved()[json::json_pointer(at + "/" + name)] = {{"min", kDefaultScaleMin},
                                                           {"max", kDefaultScaleMax}};
    }
  }
  bool varied = false, inverted = false;
  for (const search::DesignVariable& v : d->variables) {
    varied = varied || v.Varied();
    inverted = inverted || v.min > v.max;
  }
  if (!varied && !inverted) {
    r.AddIssue(at, "nothing to design: every weight scale given has min = max");
  }
}

/// A design runs one worst-case search of the full budget per curve point, per outer evaluation
/// and for the baseline (search/design.cpp), every history kept: their product is bounded.
void CheckDesignSize(StudyReader& r, const std::string& at, const DesignSpec& d, long budget) {
  const double searches = static_cast<double>(d.curve_points) + d.outer_evaluations + 1.0;
  const double total = searches * static_cast<double>(budget);
  if (total > static_cast<double>(kMaxDesignEvaluations)) {
    r.AddIssue(at + "/outer_evaluations",
               std::to_string(d.curve_points) + " curve points + " +
                   std::to_string(d.outer_evaluations) + " outer evaluations + 1 baseline, each a " +
                   "search of " + std::to_string(budget) + " evaluations, are " + ShowCount(total) +
                   " simulations, more than the limit of " +
                   ShowCount(static_cast<double>(kMaxDesignEvaluations)) +
                   " of a design; lower them or the search budget");
  }
}

/// A list whose every entry costs a whole search (warm starts, the sizing table): at most
/// kMaxSearchListEntries entries. Returns whether `list` is within it.
bool CheckListLength(StudyReader& r, const std::string& at, const json& list) {
  if (list.size() <= static_cast<std::size_t>(kMaxSearchListEntries)) return true;
  r.AddIssue(at, std::to_string(list.size()) + " entries, more than the limit of " +
                     std::to_string(kMaxSearchListEntries));
  return false;
}

}  // namespace

search::SearchSpec ReadSearchSpec(StudyReader& r, SearchKind kind,
                                  const scenario::SimulationSpec& simulation) {
  SearchSpec spec;
  if (!r.Has("/search")) {
    r.AddIssue("/search", "a search study needs a search section (uncertain set, optimiser)");
    return spec;
  }
  const json& uncertain = r.Has("/search/uncertain")
                              ? r.document().at(json::json_pointer("/search/uncertain"))
                              : json::object();
  const std::vector<std::string>& known = scenario::CaseParameterNames();
  for (const auto& [name, entry] : uncertain.items()) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      r.AddIssue("/search/uncertain/" + name,
                 "unknown parameter; known: " + scenario::CaseParameterList());
      continue;
    }
    (void)entry;
    spec.uncertain.parameters.push_back(ReadParameter(r, name));
  }
  if (kind != SearchKind::kDesign && spec.uncertain.Dimensions() == 0) {
    r.AddIssue("/search/uncertain",
               "the uncertain set is empty: give at least one parameter with min < max or a "
               "direction with range \"sphere\"");
  }
  spec.optimiser = ReadOptimiser(r, "/search/optimiser", spec.optimiser);
  if (const long dims = spec.uncertain.Dimensions(); dims > 0) {
    const long budget = SearchBudget(spec.optimiser);
    const std::string what = std::to_string(budget) + " evaluations (screening + max_evaluations + " +
                             "local_starts × local_evaluations) for " + std::to_string(dims) +
                             " searched coordinates";
    if (budget < search::kMinSearchEvaluationsPerCoordinate * dims) {
      r.AddIssue("/search/optimiser",
                 what + " cannot be called a worst case (fewer than " +
                     std::to_string(search::kMinSearchEvaluationsPerCoordinate) +
                     " per coordinate: little more than the centre and the axis points); give at "
                     "least " + std::to_string(search::kMinSearchEvaluationsPerCoordinate * dims));
    } else if (budget < search::kAdequateSearchEvaluationsPerCoordinate * dims) {
      r.AddWarning("/search/optimiser",
                   what + ": fewer than " + std::to_string(search::kAdequateSearchEvaluationsPerCoordinate) +
                       " per coordinate, so the worst case found may well be below the true one; "
                       "give at least " + std::to_string(search::kAdequateSearchEvaluationsPerCoordinate * dims));
    }
  }
  spec.runaway_wheel_momentum =
      r.OptionalNumber("/search/runaway_wheel_momentum_Nms", Bounds::Positive());
  spec.runaway_factor = r.Number("/search/runaway_factor", spec.runaway_factor,
                                 Bounds{1.0, std::nullopt, std::nullopt});

  if (r.Has("/search/warm_starts")) {
    const json& starts = r.document().at(json::json_pointer("/search/warm_starts"));
    if (kind == SearchKind::kDesign) {
      r.AddIssue("/search/warm_starts", "only meaningful for kinds worstcase and sizing");
    } else if (CheckListLength(r, "/search/warm_starts", starts)) {
      // Kept in the resolved study, so a part's report reruns with the same starts.
      r.resolved()[json::json_pointer("/search/warm_starts")] = starts;
      for (std::size_t k = 0; k < starts.size(); ++k) {
        std::string why;
        std::vector<double> x = CoordinatesOf(spec.uncertain, starts[k], &why);
        if (x.empty()) {
          r.AddIssue("/search/warm_starts/" + std::to_string(k),
                     "not a point of /search/uncertain: " + why);
        } else {
          spec.warm_starts.push_back(std::move(x));
        }
      }
    }
  }

  if (kind == SearchKind::kDesign) {
    DesignSpec& d = spec.design;
    const std::string at = "/search/design";
    ReadDesignVariables(r, at, &d);
    // Defaults that follow the scenario: the run's time limit, and a miss costing a whole wheel.
    d.capture_time_limit = r.Number(at + "/capture_time_limit_s", simulation.settings.duration,
                                    Bounds::Positive());
    d.capture_penalty = r.Number(at + "/capture_penalty_Nms",
                                 simulation.plant.limits.wheel_momentum.value_or(d.capture_penalty),
                                 Bounds::NonNegative());
    if (d.capture_time_limit > simulation.settings.duration) {
      r.AddIssue(at + "/capture_time_limit_s",
                 "above the simulation's time limit " + Str(simulation.settings.duration) +
                     " s: no run lasts that long");
    }
    d.curve_points = r.SmallInteger(at + "/curve_points", d.curve_points,
                                    Bounds{1.0, std::nullopt, 1000.0});
    d.outer_evaluations = r.Integer(at + "/outer_evaluations", d.outer_evaluations,
                                    Bounds{0.0, std::nullopt, 1.0e5});
    CheckDesignSize(r, at, d, SearchBudget(spec.optimiser));
    for (const search::DesignVariable& v : d.variables) {
      if (spec.uncertain.Find(v.name) != nullptr) {
        r.AddIssue("/search/uncertain/" + v.name,
                   "the design chooses " + v.name + ": it cannot also be uncertain");
      }
    }
  } else if (r.Has("/search/design")) {
    r.AddIssue("/search/design", "only meaningful for kind design");
  }
  if (kind == SearchKind::kSizing) {
    SizingSpec& s = spec.sizing;
    s.margin = r.Number("/search/sizing/margin", s.margin, Bounds{1.0, std::nullopt, std::nullopt});
    if (r.Has("/search/sizing/spin_max_deg_s")) {
      const json& v = r.document().at(json::json_pointer("/search/sizing/spin_max_deg_s"));
      const std::size_t entries = CheckListLength(r, "/search/sizing/spin_max_deg_s", v) ? v.size() : 0;
      for (std::size_t k = 0; k < entries; ++k) {
        s.spin_max_deg_s.push_back(r.RequiredNumber(
            "/search/sizing/spin_max_deg_s/" + std::to_string(k), Bounds::Positive()));
      }
    } else {
      r.resolved()[json::json_pointer("/search/sizing/spin_max_deg_s")] = json::array();
    }
    const SearchParameter* spin = spec.uncertain.Find("debris_spin_deg_s");
    if (!s.spin_max_deg_s.empty() && spin == nullptr) {
      r.AddIssue("/search/sizing/spin_max_deg_s",
                 "the table varies the largest spin: give search/uncertain/debris_spin_deg_s");
    }
    if (spec.uncertain.Find("wheel_momentum_max_Nms") != nullptr) {
      r.AddIssue("/search/uncertain/wheel_momentum_max_Nms",
                 "the sizing chooses H_max: it cannot be uncertain");
    }
  } else if (r.Has("/search/sizing")) {
    r.AddIssue("/search/sizing", "only meaningful for kind sizing");
  }
  return spec;
}

}  // namespace tumbledock::study
