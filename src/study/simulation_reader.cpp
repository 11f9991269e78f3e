#include "study/simulation_reader.h"

#include <cmath>
#include <memory>

#include "core/constants.h"
#include "core/diagonal_values.h"
#include "core/input_limits.h"
#include "core/error.h"
#include "scenario/auto_weights.h"

namespace tumbledock::study {

using scenario::ControlMode;
using scenario::ControlSpec;
using scenario::InitialConditions;
using scenario::SimulationSpec;

namespace {

/// Every fallback is the default-constructed spec's (scenario/simulation_spec.h), stated in the
/// study's units: its degrees come back exactly from radians (the defaults test checks it).
const SimulationSpec kDefaults;

Vector3d Degrees(const Vector3d& v) { return v * kDegToRad; }
Vector3d InDegrees(const Vector3d& v) { return v / kDegToRad; }

constexpr EnumName<dynamics::WheelEnvelope> kEnvelopes[] = {
    {dynamics::WheelEnvelope::kBall, "ball"}, {dynamics::WheelEnvelope::kBox, "box"}};
/// Where the SDRE weights come from when a study gives none (explicit R_wheel, R_thrust or
/// Q_diagonal always win): the scenario's automatic rule, or the paper's Q = I12, R̃ = 150,
/// R_F = 100 (control/sdre_weights.h).
enum class WeightSource { kAuto, kPaper };
constexpr EnumName<WeightSource> kWeightSources[] = {{WeightSource::kAuto, "auto"},
                                                    {WeightSource::kPaper, "paper"}};

constexpr EnumName<ControlMode> kControlModes[] = {
    {ControlMode::kNone, "none"}, {ControlMode::kConstant, "constant"}, {ControlMode::kSdre, "sdre"}};

/// A thrust-line offset given as magnitude [mm] and a direction in C (normalised here).
Vector3d ReadOffset(StudyReader& r, const std::string& at, double default_mm,
                    const Vector3d& default_direction) {
  const double magnitude_mm = r.Number(at + "/magnitude_mm", default_mm, Bounds::NonNegative());
  const Vector3d direction = r.Vector3(at + "/direction_C", default_direction);
  if (direction.norm() == 0.0) {
    if (magnitude_mm > 0.0) {
      r.AddIssue(at + "/direction_C", "zero direction with a non-zero magnitude; give a direction "
                                      "such as [1, 1, 1]");
    }
    return Vector3d::Zero();
  }
  return magnitude_mm * 1e-3 * direction.normalized();
}

dynamics::OrbitElements ReadOrbit(StudyReader& r) {
  const dynamics::OrbitElements& d = kDefaults.plant.orbit;
  dynamics::OrbitElements o;
  o.mu = r.Number("/orbit/mu_m3_s2", d.mu, Bounds::Positive());
  o.semi_major_axis = r.Number("/orbit/semi_major_axis_m", d.semi_major_axis, Bounds::Positive());
  o.eccentricity = r.Number("/orbit/eccentricity", d.eccentricity, Bounds{0.0, std::nullopt, 0.99});
  o.inclination = r.Number("/orbit/inclination_deg", d.inclination / kDegToRad,
                           Bounds::Closed(0, 180)) * kDegToRad;
  o.raan = r.Number("/orbit/raan_deg", d.raan / kDegToRad, Bounds::Closed(-360, 360)) * kDegToRad;
  o.argument_of_perigee = r.Number("/orbit/argument_of_perigee_deg",
                                   d.argument_of_perigee / kDegToRad,
                                   Bounds::Closed(-360, 360)) * kDegToRad;
  o.true_anomaly_at_epoch = r.Number("/orbit/true_anomaly_deg", d.true_anomaly_at_epoch / kDegToRad,
                                     Bounds::Closed(-360, 360)) * kDegToRad;
  const double perigee = o.semi_major_axis * (1.0 - o.eccentricity);
  if (perigee <= kEarthRadius) {
    r.AddIssue("/orbit", "perigee radius " + std::to_string(perigee) +
                             " m is inside the Earth (radius 6378137 m)");
  }
  return o;
}

dynamics::DebrisModel ReadDebris(StudyReader& r) {
  const dynamics::DebrisModel& defaults = kDefaults.plant.debris;
  dynamics::DebrisModel d;
  // Either principal moments or the cylinder ratio k of MODEL.md: I_D = diag(k·Izz, k·Izz, Izz).
  const bool has_inertia = r.Has("/debris/inertia_kg_m2");
  const bool has_ratio = r.Has("/debris/inertia_ratio");
  if (has_inertia && has_ratio) {
    r.AddIssue("/debris/inertia_ratio", "give either inertia_kg_m2 or inertia_ratio, not both");
  }
  if (has_ratio) {
    const double k = r.RequiredNumber("/debris/inertia_ratio", Bounds::Positive());
    const double Izz =
        r.Number("/debris/axial_inertia_kg_m2", defaults.inertia_D(2, 2), Bounds::Positive());
    d.inertia_D = Vector3d(k * Izz, k * Izz, Izz).asDiagonal();
    if (k < 0.5) {
      r.AddIssue("/debris/inertia_ratio", "k = " + std::to_string(k) + " < 0.5 violates the "
                                          "triangle inequality of a rigid body (2·k·Izz ≥ Izz)");
    }
  } else {
    d.inertia_D = r.Inertia("/debris/inertia_kg_m2", defaults.inertia_D, true);
  }
  d.grip_D = r.Vector3("/debris/grip_point_m", defaults.grip_D);
  return d;
}

dynamics::ChaserModel ReadChaser(StudyReader& r) {
  const dynamics::ChaserModel& d = kDefaults.plant.chaser;
  dynamics::ChaserModel c;
  c.mass = r.Number("/chaser/mass_kg", d.mass, Bounds::Positive());
  c.inertia_C = r.Inertia("/chaser/inertia_kg_m2", d.inertia_C, false);
  c.grip_C = r.Vector3("/chaser/grip_point_m", d.grip_C);
  c.thrust_offset_C = ReadOffset(r, "/chaser/misalignment", scenario::kDefaultMisalignmentMm,
                                 scenario::DefaultMisalignmentDirection_C());
  return c;
}

dynamics::ActuatorLimits ReadLimits(StudyReader& r) {
  dynamics::ActuatorLimits l;
  l.wheel_momentum = r.OptionalNumber("/actuators/wheel_momentum_max_Nms", Bounds::Positive());
  l.envelope = ReadEnum(r, "/actuators/envelope", kDefaults.plant.limits.envelope, kEnvelopes);
  l.wheel_torque = r.OptionalNumber("/actuators/wheel_torque_max_Nm", Bounds::Positive());
  l.thrust_per_axis = r.OptionalNumber("/actuators/thrust_max_N", Bounds::Positive());
  return l;
}

InitialConditions ReadInitial(StudyReader& r) {
  const InitialConditions& d = kDefaults.initial;
  InitialConditions ic;
  ic.q_DO = r.UnitQuaternion("/debris/attitude_q_DO", d.q_DO);
  ic.w_DI_D = Degrees(r.Vector3("/debris/spin_deg_s", InDegrees(d.w_DI_D)));
  ic.q_CD = r.UnitQuaternion("/initial/attitude_q_CD", d.q_CD);
  ic.w_CI_C = Degrees(r.Vector3("/initial/chaser_rate_deg_s", InDegrees(d.w_CI_C)));
  ic.h_w_C = r.Vector3("/initial/wheel_momentum_Nms", d.h_w_C);
  ic.r_CD_O = r.Vector3("/initial/position_m", d.r_CD_O);
  ic.v_CD_O = r.Vector3("/initial/velocity_m_s", d.v_CD_O);
  return ic;
}

/// The diagonal of the square matrix `m` from the array at `at` (present): `expected` is the
/// issue when it is not an array of m's size.
template <typename Matrix>
void ReadDiagonal(StudyReader& r, const std::string& at, const Bounds& bounds,
                  const char* expected, Matrix* m) {
  const nlohmann::json& values = r.document().at(nlohmann::json::json_pointer(at));
  const int n = static_cast<int>(m->rows());
  if (!values.is_array() || values.size() != static_cast<size_t>(n)) {
    r.AddIssue(at, expected);
    return;
  }
  for (int i = 0; i < n; ++i) (*m)(i, i) = r.RequiredNumber(at + "/" + std::to_string(i), bounds);
}

/// Q and R: explicit values (any of R_wheel, R_thrust, R_diagonal, Q_diagonal; the others the
/// paper's), or by "weights". Returns true when the automatic rule is to set them (once the whole
/// spec is read).
bool ReadWeights(StudyReader& r, const control::SdreSettings& d, control::SdreSettings* s) {
  const bool explicit_values = r.Has("/control/sdre/R_wheel") || r.Has("/control/sdre/R_thrust") ||
                               r.Has("/control/sdre/Q_diagonal") || r.Has("/control/sdre/R_diagonal");
  // Explicit values are the paper's weights with some replaced: only "auto" contradicts them.
  if (!explicit_values || r.Has("/control/sdre/weights")) {
    if (ReadEnum(r, "/control/sdre/weights", WeightSource::kAuto, kWeightSources) ==
        WeightSource::kAuto) {
      if (!explicit_values) return true;
      r.AddIssue("/control/sdre/weights", "\"auto\" derives the weights: give either it or "
                                          "explicit R_wheel, R_thrust, R_diagonal, Q_diagonal, "
                                          "not both");
    }
  }
  s->R.setZero();
  if (r.Has("/control/sdre/R_diagonal")) {
    // Per-axis R (as the automatic rule writes it for a feasibility study's parts).
    if (r.Has("/control/sdre/R_wheel") || r.Has("/control/sdre/R_thrust")) {
      r.AddIssue("/control/sdre/R_diagonal", "give either R_diagonal or R_wheel and R_thrust");
    }
    ReadDiagonal(r, "/control/sdre/R_diagonal", Bounds::Positive(), "expected 6 positive numbers",
                 &s->R);
  } else {
    // R = diag(R̃·I3, R_F·I3) (control/sdre_weights.h).
    const double r_wheel = r.Number("/control/sdre/R_wheel", d.R(0, 0), Bounds::Positive());
    const double r_thrust = r.Number("/control/sdre/R_thrust", d.R(3, 3), Bounds::Positive());
    s->R.diagonal() << r_wheel, r_wheel, r_wheel, r_thrust, r_thrust, r_thrust;
  }
  s->Q = d.Q;
  if (r.Has("/control/sdre/Q_diagonal")) {
    ReadDiagonal(r, "/control/sdre/Q_diagonal", Bounds::NonNegative(),
                 "expected 12 non-negative numbers", &s->Q);
  } else {
    r.resolved()[nlohmann::json::json_pointer("/control/sdre/Q_diagonal")] = DiagonalValues(d.Q);
  }
  return false;
}

/// `auto_weights` is set when the weights are to come from the automatic rule.
ControlSpec ReadControl(StudyReader& r, const dynamics::ChaserModel& chaser, bool* auto_weights) {
  *auto_weights = false;
  const ControlSpec& d = kDefaults.control;
  ControlSpec c;
  c.mode = ReadEnum(r, "/control/mode", d.mode, kControlModes);
  if (c.mode == ControlMode::kConstant) {
    c.constant_tau_w_C = r.Vector3("/control/constant/wheel_torque_C_Nm", d.constant_tau_w_C);
    c.constant_F_O = r.Vector3("/control/constant/thrust_O_N", d.constant_F_O);
  } else if (r.Has("/control/constant")) {
    r.AddIssue("/control/constant", "only meaningful with \"mode\": \"constant\"");
  }
  if (c.mode == ControlMode::kSdre) {
    control::SdreSettings& s = c.sdre;
    *auto_weights = ReadWeights(r, d.sdre, &s);
    s.feedforward = r.Boolean("/control/sdre/feedforward", d.sdre.feedforward);
    s.coupled_input = r.Boolean("/control/sdre/coupled_input", d.sdre.coupled_input);
    s.scale_into_limits = r.Boolean("/control/sdre/scale_into_limits", d.sdre.scale_into_limits);
    // By default the controller believes in the true misalignment (the paper's assumption).
    const double true_mm = chaser.thrust_offset_C.norm() * 1e3;
    const Vector3d true_dir =
        true_mm > 0 ? Vector3d(chaser.thrust_offset_C.normalized())
                    : scenario::DefaultMisalignmentDirection_C();
    s.assumed_thrust_offset_C = ReadOffset(r, "/control/sdre/assumed_misalignment", true_mm, true_dir);
  } else if (r.Has("/control/sdre")) {
    r.AddIssue("/control/sdre", "only meaningful with \"mode\": \"sdre\"");
  }
  return c;
}

/// A run's control steps (duration × rate: time) and kept trajectory samples (duration / output
/// step: memory, a simulation keeps every one) within core/input_limits.h, checked before the run.
void CheckRunSize(StudyReader& r, const sim::SimulationSettings& s) {
  const std::string duration_at =
      r.Has("/simulation/duration_orbits") ? "/simulation/duration_orbits" : "/simulation/duration_s";
  const double steps = s.duration / s.control_period;
  if (!(steps <= kMaxControlSteps)) {
    r.AddIssue(duration_at, "a duration of " + ShowNumber(s.duration) + " s at " +
                                ShowNumber(1.0 / s.control_period) + " Hz (/control/rate_hz) is " +
                                ShowCount(steps) + " control steps, more than the limit of " +
                                ShowCount(kMaxControlSteps) +
                                "; shorten the run or lower the control rate");
    return;
  }
  const double samples = s.duration / s.output_step + 1.0;
  constexpr auto kMaxSamples = static_cast<double>(kMaxTrajectorySamples);
  if (!(samples <= kMaxSamples)) {
    r.AddIssue("/simulation/output_step_s",
               "an output step of " + ShowNumber(s.output_step) + " s over " +
                   ShowNumber(s.duration) + " s keeps " + ShowCount(samples) +
                   " trajectory samples, more than the limit of " + ShowCount(kMaxSamples) +
                   "; give an output step of at least " +
                   ShowNumber(s.duration / (kMaxSamples - 1.0)) + " s");
  }
}

sim::SimulationSettings ReadSettings(StudyReader& r, const dynamics::OrbitElements& orbit) {
  const sim::SimulationSettings& d = kDefaults.settings;
  sim::SimulationSettings s;
  const double rate_hz = r.Number("/control/rate_hz", 1.0 / d.control_period, Bounds::Positive());
  s.control_period = 1.0 / rate_hz;
  if (r.Has("/simulation/duration_orbits")) {
    if (r.Has("/simulation/duration_s")) {
      r.AddIssue("/simulation/duration_orbits", "give either duration_s or duration_orbits, not both");
    }
    const double period = 2.0 * kPi * std::sqrt(std::pow(orbit.semi_major_axis, 3) / orbit.mu);
    const double orbits = r.RequiredNumber("/simulation/duration_orbits", Bounds::Positive());
    // Whole control periods only: the run ends on the control grid nearest to the request.
    s.duration = std::round(orbits * period / s.control_period) * s.control_period;
  } else {
    s.duration = r.Number("/simulation/duration_s", d.duration, Bounds::Positive());
  }
  s.integration_substeps = r.SmallInteger("/simulation/integration_substeps",
                                          d.integration_substeps, Bounds::Closed(1, 1000));
  s.output_step = r.Number("/simulation/output_step_s", d.output_step, Bounds::Positive());
  const double ratio = s.output_step / s.control_period;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 1.0 - 1e-9) {
    r.AddIssue("/simulation/output_step_s",
               "must be a whole multiple of the control period 1/rate_hz = " +
                   std::to_string(s.control_period) + " s");
  }
  CheckRunSize(r, s);
  s.stop_at_capture = r.Boolean("/simulation/stop_at_capture", d.stop_at_capture);
  const sim::CaptureTolerances& c = d.capture;
  s.capture.distance = r.Number("/simulation/capture/distance_m", c.distance, Bounds::Positive());
  s.capture.speed = r.Number("/simulation/capture/speed_m_s", c.speed, Bounds::Positive());
  s.capture.attitude = r.Number("/simulation/capture/attitude_deg", c.attitude / kDegToRad,
                                Bounds::Positive()) * kDegToRad;
  s.capture.rate =
      r.Number("/simulation/capture/rate_deg_s", c.rate / kDegToRad, Bounds::Positive()) * kDegToRad;
  s.capture.dwell = r.Number("/simulation/capture/dwell_s", c.dwell, Bounds::NonNegative());
  s.divergence_distance =
      r.Number("/simulation/divergence_distance_m", d.divergence_distance, Bounds::Positive());
  return s;
}

}  // namespace

SimulationSpec ReadSimulationSpec(StudyReader& r) {
  SimulationSpec spec;
  spec.plant.orbit = ReadOrbit(r);
  spec.plant.debris = ReadDebris(r);
  spec.plant.chaser = ReadChaser(r);
  spec.plant.limits = ReadLimits(r);
  spec.initial = ReadInitial(r);
  bool auto_weights = false;
  spec.control = ReadControl(r, spec.plant.chaser, &auto_weights);
  spec.settings = ReadSettings(r, spec.plant.orbit);
  if (auto_weights && !r.HasIssues()) {
    try {
      scenario::ApplyAutoWeights(&spec);
    } catch (const ConfigError& e) {
      for (const ConfigIssue& issue : e.issues()) r.AddIssue("/control/sdre/weights", issue.message);
    }
  }
  // The controller's feedforward predicts over the hold it is applied for.
  spec.control.sdre.hold_period = spec.settings.control_period;
  return spec;
}

}  // namespace tumbledock::study
