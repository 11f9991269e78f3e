#include "scenario/case_parameters.h"

#include <cmath>
#include <stdexcept>

#include "control/weight_design.h"
#include "core/constants.h"

namespace tumbledock::scenario {

const std::vector<CaseParameterInfo>& CaseParameterCatalogue() {
  constexpr ParameterRange kAny{};
  // Upper limits: orders of magnitude past any mission (the fastest tumbling debris observed
  // spins at tens of deg/s; a 10 Hz controller cannot follow more than a few hundred), only to
  // keep sampled and searched ranges finite for the integrator and NLopt.
  constexpr ParameterRange kSpin{0.0, std::nullopt, 3600.0};         // 10 rev/s [deg/s]
  constexpr ParameterRange kMisalignment{0.0, std::nullopt, 1.0e4};  // 10 m [mm]
  constexpr ParameterRange kScale{std::nullopt, 0.0, 1.0e3};         // [-]
  constexpr ParameterRange kWeight{std::nullopt, 0.0, 1.0e12};       // [-]
  constexpr ParameterRange kMomentum{std::nullopt, 0.0, 1.0e6};      // [N·m·s]
  constexpr ParameterRange kDistance{std::nullopt, 0.0, 1.0e9};      // [m]
  // k ≥ 0.5: below it I_D = diag(k·Izz, k·Izz, Izz) violates the triangle inequality.
  constexpr ParameterRange kRigidBodyRatio{0.5, std::nullopt, 1.0e3};
  static const std::vector<CaseParameterInfo> catalogue = {
      {"debris_spin_deg_s", ParameterShape::kScalar, kSpin, false, "|w_DI_D| [deg/s]"},
      {"debris_spin_direction", ParameterShape::kDirection, kAny, false, "direction of w_DI_D in D"},
      {"inertia_ratio", ParameterShape::kScalar, kRigidBodyRatio, true,
       "k: I_D = diag(k·Izz, k·Izz, Izz) [-]"},
      {"misalignment_mm", ParameterShape::kScalar, kMisalignment, true, "|d_C| [mm]"},
      {"misalignment_direction", ParameterShape::kDirection, kAny, false, "direction of d_C in C"},
      {"attitude_bandwidth_scale", ParameterShape::kScalar, kScale, true,
       "s_a: the attitude loop s_a times faster (Q_ω ÷ s_a², R̃ ÷ s_a⁴) [-]"},
      {"translation_bandwidth_scale", ParameterShape::kScalar, kScale, true,
       "s_t: the translation loop s_t times faster (Q_v ÷ s_t², R_F ÷ s_t⁴) [-]"},
      {"R_wheel", ParameterShape::kScalar, kWeight, true, "R̃ of R = diag(R̃·I3, R_F·I3) [-]"},
      {"R_thrust", ParameterShape::kScalar, kWeight, true, "R_F of R = diag(R̃·I3, R_F·I3) [-]"},
      {"wheel_momentum_max_Nms", ParameterShape::kScalar, kMomentum, false, "H_max [N·m·s]"},
      {"initial_position_offset_m", ParameterShape::kVector, kAny, false,
       "added to the base r_CD_O in O [m]"},
      {"initial_velocity_offset_m_s", ParameterShape::kVector, kAny, false,
       "added to the base v_CD_O in O [m/s]"},
      {"divergence_distance_m", ParameterShape::kScalar, kDistance, false,
       "the run's divergence distance [m]"},
  };
  return catalogue;
}

const CaseParameterInfo* FindCaseParameter(const std::string& name) {
  for (const CaseParameterInfo& p : CaseParameterCatalogue()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string CaseParameterList() {
  std::string list;
  for (const CaseParameterInfo& p : CaseParameterCatalogue()) {
    list += (list.empty() ? "" : ", ") + std::string(p.name);
  }
  return list;
}

const std::vector<std::string>& CaseParameterNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const CaseParameterInfo& p : CaseParameterCatalogue()) n.push_back(p.name);
    return n;
  }();
  return names;
}

int ValueSize(ParameterShape shape) { return shape == ParameterShape::kScalar ? 1 : 3; }

const std::vector<double>* CaseParameters::Find(const std::string& name) const {
  for (const NamedValue& v : values) {
    if (v.name == name) return &v.value;
  }
  return nullptr;
}

SimulationSpec ApplyCaseParameters(const SimulationSpec& base,
                                   const CaseParameters& parameters,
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
  // The scales act on the base weights (given or automatic); an R_wheel or R_thrust of the same
  // case then sets its entries outright.
  const std::optional<double> s_a = scalar("attitude_bandwidth_scale");
  const std::optional<double> s_t = scalar("translation_bandwidth_scale");
  if (s_a || s_t) {
    require((!s_a || *s_a > 0) && (!s_t || *s_t > 0), "bandwidth scales must be > 0");
    control::ScaleBandwidths(s_a.value_or(1.0), s_t.value_or(1.0), &spec.control.sdre.Q,
                             &spec.control.sdre.R);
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

CaseOutcome RunCase(const SimulationSpec& spec) {
  const dynamics::Plant plant(spec.plant);
  const dynamics::PlantState initial = InitialPlantState(spec, plant);
  const sim::ControlLaw law = MakeControlLaw(spec, plant);
  CaseOutcome outcome;
  outcome.metrics = sim::Simulate(plant, initial, law, spec.settings);
  outcome.wheel_momentum_limit = spec.plant.limits.wheel_momentum;
  return outcome;
}

CaseOutcome RunCaseAt(const SimulationSpec& base, const CaseParameters& parameters,
                      bool assumed_misalignment_follows_true) {
  return RunCase(ApplyCaseParameters(base, parameters, assumed_misalignment_follows_true));
}

}  // namespace tumbledock::scenario
