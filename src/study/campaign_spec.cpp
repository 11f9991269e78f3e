#include "study/campaign_spec.h"

#include <cmath>
#include <stdexcept>

#include "core/constants.h"

namespace tumbledock::study {
namespace {

using analysis::DistributionKind;
using nlohmann::json;

enum class Shape { kScalar, kDirection, kVector };

struct ParameterInfo {
  const char* name;
  Shape shape;
  Bounds bounds;  ///< on every value a scalar parameter may take
};

const std::vector<ParameterInfo>& Catalogue() {
  static const std::vector<ParameterInfo> catalogue = {
      {"debris_spin_deg_s", Shape::kScalar, Bounds::NonNegative()},
      {"debris_spin_direction", Shape::kDirection, {}},
      {"inertia_ratio", Shape::kScalar, Bounds{0.5, std::nullopt, std::nullopt}},
      {"misalignment_mm", Shape::kScalar, Bounds::NonNegative()},
      {"misalignment_direction", Shape::kDirection, {}},
      {"R_wheel", Shape::kScalar, Bounds::Positive()},
      {"R_thrust", Shape::kScalar, Bounds::Positive()},
      {"wheel_momentum_max_Nms", Shape::kScalar, Bounds::Positive()},
      {"initial_position_offset_m", Shape::kVector, {}},
      {"initial_velocity_offset_m_s", Shape::kVector, {}},
      {"divergence_distance_m", Shape::kScalar, Bounds::Positive()},
  };
  return catalogue;
}

const ParameterInfo* FindInfo(const std::string& name) {
  for (const ParameterInfo& p : Catalogue()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string KnownNames() {
  std::string list;
  for (const ParameterInfo& p : Catalogue()) list += (list.empty() ? "" : ", ") + std::string(p.name);
  return list;
}

std::vector<double> ToVector(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

analysis::ParameterDistribution ReadDistribution(StudyReader& r, const std::string& name,
                                                 const ParameterInfo& info) {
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
    d.min = r.RequiredNumber(at + "/min", info.bounds);
    d.max = r.RequiredNumber(at + "/max", info.bounds);
    if (d.min > d.max) {
      r.AddIssue(at + "/min", "min = " + std::to_string(d.min) + " is above max = " +
                                  std::to_string(d.max) + "; swap them");
    }
  } else if (kind == "normal") {
    d.kind = DistributionKind::kNormal;
    if (info.shape == Shape::kScalar) {
      d.mean = {r.RequiredNumber(at + "/mean", info.bounds)};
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
      d.value = {r.RequiredNumber(at + "/value", info.bounds)};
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

analysis::GridAxis ReadAxis(StudyReader& r, const std::string& name, const ParameterInfo& info) {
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
      axis.values.push_back(r.RequiredNumber(at + "/values/" + std::to_string(k), info.bounds));
    }
    if (axis.values.empty()) r.AddIssue(at + "/values", "a sweep axis needs at least one value");
    if (r.Has(at + "/min") || r.Has(at + "/max") || r.Has(at + "/points")) {
      r.AddIssue(at, "give either values or min/max/points, not both");
    }
    return axis;
  }
  const double lo = r.RequiredNumber(at + "/min", info.bounds);
  const double hi = r.RequiredNumber(at + "/max", info.bounds);
  const long points = r.Integer(at + "/points", 11, Bounds{1.0, std::nullopt, 100000.0});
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

}  // namespace

const std::vector<std::string>& CampaignParameterNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ParameterInfo& p : Catalogue()) n.push_back(p.name);
    return n;
  }();
  return names;
}

analysis::CampaignDesign ReadCampaignDesign(StudyReader& r, bool sweep, std::uint64_t seed) {
  analysis::CampaignDesign design;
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
    long cases = 1;
    for (const auto& [name, axis_json] : section["grid"].items()) {
      const ParameterInfo* info = FindInfo(name);
      if (info == nullptr) {
        r.AddIssue("/campaign/grid/" + name, "unknown parameter; known: " + KnownNames());
        continue;
      }
      design.grid.push_back(ReadAxis(r, name, *info));
      cases *= std::max<long>(1, static_cast<long>(design.grid.back().values.size()));
    }
    design.cases = cases;  // not written into the resolved study: a sweep must not give it
    return design;
  }
  if (section.contains("grid")) {
    r.AddIssue("/campaign/grid", "a grid belongs to kind sweep; a montecarlo draws parameters");
  }
  design.cases = r.Integer("/campaign/cases", 0, Bounds{1.0, std::nullopt, 1.0e7});
  if (!r.Has("/campaign/cases")) r.AddIssue("/campaign/cases", "missing: the number of cases N");
  const std::string sampling = r.Choice("/campaign/sampling", "random", {"random", "lhs", "sobol"});
  design.sampling = sampling == "lhs"     ? analysis::Sampling::kLatinHypercube
                    : sampling == "sobol" ? analysis::Sampling::kSobol
                                          : analysis::Sampling::kRandom;
  if (section.contains("parameters") && section["parameters"].is_object()) {
    for (const auto& [name, distribution] : section["parameters"].items()) {
      const ParameterInfo* info = FindInfo(name);
      if (info == nullptr) {
        r.AddIssue("/campaign/parameters/" + name, "unknown parameter; known: " + KnownNames());
        continue;
      }
      design.parameters.push_back(ReadDistribution(r, name, *info));
    }
  } else {
    r.resolved()[json::json_pointer("/campaign/parameters")] = json::object();
  }
  if (design.sampling == analysis::Sampling::kSobol) {
    int dimensions = 0;
    for (const analysis::ParameterDistribution& p : design.parameters) dimensions += p.Dimensions();
    if (dimensions > 3667) r.AddIssue("/campaign/parameters", "Sobol supports 3667 dimensions");
  }
  return design;
}

SimulationSpec ApplyCaseParameters(const SimulationSpec& base,
                                   const analysis::CaseParameters& parameters,
                                   bool assumed_follows_true) {
  SimulationSpec spec = base;
  auto scalar = [&](const char* name) -> std::optional<double> {
    const std::vector<double>* v = parameters.Find(name);
    if (v == nullptr) return std::nullopt;
    if (v->size() != 1 || !std::isfinite((*v)[0])) {
      throw std::invalid_argument(std::string(name) + ": not a finite number");
    }
    return (*v)[0];
  };
  auto vector = [&](const char* name) -> std::optional<Vector3d> {
    const std::vector<double>* v = parameters.Find(name);
    if (v == nullptr) return std::nullopt;
    if (v->size() != 3) throw std::invalid_argument(std::string(name) + ": not 3 components");
    const Vector3d x((*v)[0], (*v)[1], (*v)[2]);
    if (!x.allFinite()) throw std::invalid_argument(std::string(name) + ": not finite");
    return x;
  };
  auto direction = [&](const char* name) -> std::optional<Vector3d> {
    std::optional<Vector3d> d = vector(name);
    if (d && d->norm() == 0.0) throw std::invalid_argument(std::string(name) + ": zero vector");
    if (d) d = d->normalized();
    return d;
  };
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };

  // Spin: magnitude and direction separately; a zero base spin has no direction to keep.
  const Vector3d w0 = base.initial.w_DI_D;
  const Vector3d w0_dir = w0.norm() > 0 ? Vector3d(w0.normalized()) : Vector3d(0, 0, 1);
  const std::optional<double> spin_deg_s = scalar("debris_spin_deg_s");
  const std::optional<Vector3d> spin_dir = direction("debris_spin_direction");
  if (spin_deg_s || spin_dir) {
    require(!spin_deg_s || *spin_deg_s >= 0, "debris_spin_deg_s < 0");
    const double magnitude = spin_deg_s ? *spin_deg_s * kDegToRad : w0.norm();
    spec.initial.w_DI_D = magnitude * (spin_dir ? *spin_dir : w0_dir);
  }
  if (const std::optional<double> k = scalar("inertia_ratio")) {
    require(*k >= 0.5, "inertia_ratio k = " + std::to_string(*k) +
                           " < 0.5 violates the triangle inequality of a rigid body");
    const double Izz = base.plant.debris.inertia_D(2, 2);
    spec.plant.debris.inertia_D = Vector3d(*k * Izz, *k * Izz, Izz).asDiagonal();
  }
  const Vector3d d0 = base.plant.chaser.thrust_offset_C;
  const Vector3d d0_dir = d0.norm() > 0 ? Vector3d(d0.normalized()) : Vector3d(1, 1, 1).normalized();
  const std::optional<double> mis_mm = scalar("misalignment_mm");
  const std::optional<Vector3d> mis_dir = direction("misalignment_direction");
  if (mis_mm || mis_dir) {
    require(!mis_mm || *mis_mm >= 0, "misalignment_mm < 0");
    const double magnitude = mis_mm ? *mis_mm * 1e-3 : d0.norm();
    spec.plant.chaser.thrust_offset_C = magnitude * (mis_dir ? *mis_dir : d0_dir);
    if (assumed_follows_true) {
      spec.control.sdre.assumed_thrust_offset_C = spec.plant.chaser.thrust_offset_C;
    }
  }
  if (const std::optional<double> r = scalar("R_wheel")) {
    require(*r > 0, "R_wheel must be > 0");
    spec.control.sdre.R.diagonal().head<3>().setConstant(*r);
  }
  if (const std::optional<double> r = scalar("R_thrust")) {
    require(*r > 0, "R_thrust must be > 0");
    spec.control.sdre.R.diagonal().tail<3>().setConstant(*r);
  }
  if (const std::optional<double> h = scalar("wheel_momentum_max_Nms")) {
    require(*h > 0, "wheel_momentum_max_Nms must be > 0");
    spec.plant.limits.wheel_momentum = *h;
  }
  if (const std::optional<Vector3d> dr = vector("initial_position_offset_m")) {
    spec.initial.r_CD_O += *dr;
  }
  if (const std::optional<Vector3d> dv = vector("initial_velocity_offset_m_s")) {
    spec.initial.v_CD_O += *dv;
  }
  if (const std::optional<double> d = scalar("divergence_distance_m")) {
    require(*d > 0, "divergence_distance_m must be > 0");
    spec.settings.divergence_distance = *d;
  }
  return spec;
}

analysis::CaseOutcome RunCase(const SimulationSpec& spec) {
  const dynamics::Plant plant(spec.plant);
  const dynamics::PlantState initial = InitialPlantState(spec, plant);
  const sim::ControlLaw law = MakeControlLaw(spec, plant);
  analysis::CaseOutcome outcome;
  outcome.metrics = sim::Simulate(plant, initial, law, spec.settings);
  outcome.wheel_momentum_limit = spec.plant.limits.wheel_momentum;
  return outcome;
}

}  // namespace tumbledock::study
