#include "study/campaign_spec.h"

#include <cmath>
#include <stdexcept>

#include "core/constants.h"
#include "core/input_limits.h"
#include "scenario/case_parameters.h"

namespace tumbledock::study {
namespace {

using analysis::DistributionKind;
using nlohmann::json;

using scenario::CaseParameterInfo;
using scenario::ParameterShape;
using Shape = scenario::ParameterShape;

std::vector<double> ToVector(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// The cases of a sweep grid (the product of its axes' points), refused above
/// kMaxCampaignCases at /campaign/grid before any case exists. Multiplied as doubles: three
/// axes of 10⁵ points overflow nothing but would allocate 10¹⁵ case records.
long CheckedGridCases(StudyReader& r, const std::vector<analysis::GridAxis>& grid) {
  double cases = 1.0;
  std::string product;
  for (const analysis::GridAxis& axis : grid) {
    cases *= static_cast<double>(std::max<std::size_t>(1, axis.values.size()));
    product += (product.empty() ? "" : " × ") + std::to_string(axis.values.size()) + " " + axis.name;
  }
  if (cases > static_cast<double>(kMaxCampaignCases)) {
    r.AddIssue("/campaign/grid", "the grid has " + ShowCount(cases) + " cases (" + product +
                                     "), more than the limit of " +
                                     ShowCount(static_cast<double>(kMaxCampaignCases)) +
                                     " cases of a campaign; use fewer points per axis");
    return 1;
  }
  return static_cast<long>(cases);
}

analysis::ParameterDistribution ReadDistribution(StudyReader& r, const std::string& name,
                                                 const CaseParameterInfo& info) {
  const std::string at = "/campaign/parameters/" + name;
  analysis::ParameterDistribution d;
  d.name = name;
  d.size = info.shape == Shape::kScalar ? 1 : 3;
  std::vector<std::string> allowed;
  switch (info.shape) {
    case Shape::kScalar: allowed = {"uniform", "normal", "fixed"}; break;
    case Shape::kDirection: allowed = {"sphere", "fixed"}; break;
    case Shape::kVector: allowed = {"normal", "fixed"}; break;
  }
  const std::string kind = r.Choice(at + "/distribution", allowed.front(), allowed);
  if (kind == "uniform") {
    d.kind = DistributionKind::kUniform;
    d.min = r.RequiredNumber(at + "/min", BoundsOf(info.range));
    d.max = r.RequiredNumber(at + "/max", BoundsOf(info.range));
    if (d.min > d.max) {
      r.AddIssue(at + "/min", "min = " + std::to_string(d.min) + " is above max = " +
                                  std::to_string(d.max) + "; swap them");
    }
  } else if (kind == "normal") {
    d.kind = DistributionKind::kNormal;
    if (info.shape == Shape::kScalar) {
      d.mean = {r.RequiredNumber(at + "/mean", BoundsOf(info.range))};
      d.sigma = {r.RequiredNumber(at + "/sigma", Bounds::NonNegative())};
    } else {
      // Offsets: zero mean by default; σ per component or one σ for all three.
      d.mean = ToVector(r.Vector3(at + "/mean", Vector3d::Zero()));
      if (r.Has(at + "/sigma") &&
          r.document().at(json::json_pointer(at + "/sigma")).is_number()) {
        const double s = r.RequiredNumber(at + "/sigma", Bounds::NonNegative());
        d.sigma = {s, s, s};
      } else if (r.Has(at + "/sigma")) {
        d.sigma = ToVector(r.Vector3(at + "/sigma", Vector3d::Zero()));
        for (std::size_t k = 0; k < 3; ++k) {
          if (d.sigma[k] < 0) {
            r.AddIssue(at + "/sigma/" + std::to_string(k), "a standard deviation must be ≥ 0");
          }
        }
      } else {
        r.AddIssue(at + "/sigma", "missing: a normal distribution needs sigma");
      }
    }
  } else if (kind == "sphere") {
    d.kind = DistributionKind::kSphere;
  } else {
    d.kind = DistributionKind::kFixed;
    if (info.shape == Shape::kScalar) {
      d.value = {r.RequiredNumber(at + "/value", BoundsOf(info.range))};
    } else {
      const Vector3d v = r.Vector3(at + "/value", Vector3d::Zero());
      if (!r.Has(at + "/value")) r.AddIssue(at + "/value", "missing: a fixed parameter needs a value");
      if (info.shape == Shape::kDirection && v.norm() == 0.0 && r.Has(at + "/value")) {
        r.AddIssue(at + "/value", "a direction cannot be the zero vector");
      }
      d.value = ToVector(v);
    }
  }
  for (const char* key : {"min", "max", "mean", "sigma", "value"}) {
    const bool used = (d.kind == DistributionKind::kUniform && (key == std::string("min") ||
                                                                key == std::string("max"))) ||
                      (d.kind == DistributionKind::kNormal && (key == std::string("mean") ||
                                                               key == std::string("sigma"))) ||
                      (d.kind == DistributionKind::kFixed && key == std::string("value"));
    if (!used && r.Has(at + "/" + key)) {
      r.AddIssue(at + "/" + key, std::string("not used by a \"") + kind + "\" distribution");
    }
  }
  return d;
}

analysis::GridAxis ReadAxis(StudyReader& r, const std::string& name, const CaseParameterInfo& info) {
  const std::string at = "/campaign/grid/" + name;
  analysis::GridAxis axis;
  axis.name = name;
  if (info.shape != Shape::kScalar) {
    r.AddIssue(at, "a sweep axis must be a scalar parameter; " + name + " is a vector");
    return axis;
  }
  if (r.Has(at + "/values")) {
    const json& values = r.document().at(json::json_pointer(at + "/values"));
    for (std::size_t k = 0; k < values.size(); ++k) {
      axis.values.push_back(r.RequiredNumber(at + "/values/" + std::to_string(k), BoundsOf(info.range)));
    }
    if (axis.values.empty()) r.AddIssue(at + "/values", "a sweep axis needs at least one value");
    if (r.Has(at + "/min") || r.Has(at + "/max") || r.Has(at + "/points")) {
      r.AddIssue(at, "give either values or min/max/points, not both");
    }
    return axis;
  }
  const double lo = r.RequiredNumber(at + "/min", BoundsOf(info.range));
  const double hi = r.RequiredNumber(at + "/max", BoundsOf(info.range));
  const long points =
      r.Integer(at + "/points", analysis::GridAxis::kDefaultPoints, Bounds{1.0, std::nullopt, 100000.0});
  if (lo > hi) {
    r.AddIssue(at + "/min", "min = " + std::to_string(lo) + " is above max = " +
                                std::to_string(hi) + "; swap them");
  }
  if (points == 1 && lo != hi) {
    r.AddIssue(at + "/points", "one point needs min = max (or give values)");
  }
  for (long k = 0; k < points; ++k) {
    axis.values.push_back(points == 1 ? lo
                                      : lo + (hi - lo) * static_cast<double>(k) /
                                                 static_cast<double>(points - 1));
  }
  return axis;
}

std::vector<analysis::ParameterDistribution> ReadDistributions(StudyReader& r) {
  std::vector<analysis::ParameterDistribution> parameters;
  const json& section = r.document().at(json::json_pointer("/campaign"));
  if (section.contains("parameters") && section["parameters"].is_object()) {
    for (const auto& [name, distribution] : section["parameters"].items()) {
      const CaseParameterInfo* info = scenario::FindCaseParameter(name);
      if (info == nullptr) {
        r.AddIssue("/campaign/parameters/" + name, "unknown parameter; known: " + scenario::CaseParameterList());
        continue;
      }
      parameters.push_back(ReadDistribution(r, name, *info));
    }
  } else {
    r.resolved()[json::json_pointer("/campaign/parameters")] = json::object();
  }
  return parameters;
}

}  // namespace

analysis::CampaignDesign ReadUncertainty(StudyReader& r, const std::string& kind,
                                         std::uint64_t seed) {
  analysis::CampaignDesign design;
  design.seed = seed;
  if (!r.Has("/campaign")) {
    r.AddIssue("/campaign", "a " + kind +
                                " study needs a campaign section: its parameters are the "
                                "uncertainty");
    return design;
  }
  const json& section = r.document().at(json::json_pointer("/campaign"));
  for (const char* key : {"cases", "sampling", "grid"}) {
    if (section.contains(key)) {
      r.AddIssue(std::string("/campaign/") + key,
                 "not used by a " + kind + " study: it reads the parameters' distributions only "
                 "and draws its own samples (/" + kind + ")");
    }
  }
  design.parameters = ReadDistributions(r);
  int dimensions = 0;
  for (const analysis::ParameterDistribution& p : design.parameters) dimensions += p.Dimensions();
  if (dimensions == 0 && !r.HasIssues()) {
    r.AddIssue("/campaign/parameters",
               "nothing is uncertain: give at least one parameter with a distribution other than "
               "fixed");
  }
  return design;
}

analysis::CampaignDesign ReadCampaignDesign(StudyReader& r, bool sweep, std::uint64_t seed) {
  analysis::CampaignDesign design;  // its in-class defaults are the fallbacks below
  design.seed = seed;
  design.kind = sweep ? analysis::CampaignKind::kSweep : analysis::CampaignKind::kMonteCarlo;
  if (!r.Has("/campaign")) {
    r.AddIssue("/campaign", std::string("a ") + (sweep ? "sweep" : "montecarlo") +
                                " study needs a campaign section");
    return design;
  }
  const json& section = r.document().at(json::json_pointer("/campaign"));
  if (sweep) {
    for (const char* key : {"cases", "sampling", "parameters"}) {
      if (section.contains(key)) {
        r.AddIssue(std::string("/campaign/") + key,
                   "not used by a sweep (its cases are the grid's points; use kind montecarlo)");
      }
    }
    if (!section.contains("grid") || !section["grid"].is_object() || section["grid"].empty()) {
      r.AddIssue("/campaign/grid", "a sweep needs a grid of one to three parameters");
      return design;
    }
    if (section["grid"].size() > 3) {
      r.AddIssue("/campaign/grid", "a sweep grid has one to three parameters, got " +
                                       std::to_string(section["grid"].size()));
    }
    for (const auto& [name, axis_json] : section["grid"].items()) {
      const CaseParameterInfo* info = scenario::FindCaseParameter(name);
      if (info == nullptr) {
        r.AddIssue("/campaign/grid/" + name, "unknown parameter; known: " + scenario::CaseParameterList());
        continue;
      }
      design.grid.push_back(ReadAxis(r, name, *info));
    }
    // not written into the resolved study: a sweep must not give it
    design.cases = CheckedGridCases(r, design.grid);
    return design;
  }
  if (section.contains("grid")) {
    r.AddIssue("/campaign/grid", "a grid belongs to kind sweep; a montecarlo draws parameters");
  }
  design.cases = r.Integer("/campaign/cases", design.cases,
                           Bounds{1.0, std::nullopt, static_cast<double>(kMaxCampaignCases)});
  if (!r.Has("/campaign/cases")) r.AddIssue("/campaign/cases", "missing: the number of cases N");
  const std::string sampling =
      r.Choice("/campaign/sampling", ToString(design.sampling), {"random", "lhs", "sobol"});
  design.sampling = sampling == "lhs"     ? analysis::Sampling::kLatinHypercube
                    : sampling == "sobol" ? analysis::Sampling::kSobol
                                          : analysis::Sampling::kRandom;
  design.parameters = ReadDistributions(r);
  int dimensions = 0;
  for (const analysis::ParameterDistribution& p : design.parameters) dimensions += p.Dimensions();
  if (design.sampling == analysis::Sampling::kSobol && dimensions > 3667) {
    r.AddIssue("/campaign/parameters", "Sobol supports 3667 dimensions");
  }
  // A Latin hypercube holds one permutation of the N cases per dimension (analysis/sampling.cpp).
  const double permutation_entries = static_cast<double>(design.cases) * dimensions;
  if (design.sampling == analysis::Sampling::kLatinHypercube &&
      permutation_entries > kMaxLatinHypercubeEntries) {
    r.AddIssue("/campaign/cases",
               "a Latin hypercube of " + std::to_string(design.cases) + " cases over " +
                   std::to_string(dimensions) + " dimensions holds " +
                   ShowCount(permutation_entries) + " permutation entries, more than the limit of " +
                   ShowCount(kMaxLatinHypercubeEntries) +
                   "; use fewer cases or sampling \"sobol\" or \"random\" (no such table)");
  }
  return design;
}

}  // namespace tumbledock::study
