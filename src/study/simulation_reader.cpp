#include "study/simulation_reader.h"

#include <cmath>
#include <memory>

#include "core/constants.h"
#include "control/sdre_weights.h"
#include "math/rotation.h"

namespace tumbledock::study {

using scenario::ControlMode;
using scenario::ControlSpec;
using scenario::InitialConditions;
using scenario::SimulationSpec;

namespace {

constexpr double kDefaultAltitude = 750.0e3;  ///< [m] paper Table I ("Attitude, km 750")

Vector3d Degrees(const Vector3d& v) { return v * kDegToRad; }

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
  dynamics::OrbitElements o;
  o.mu = r.Number("/orbit/mu_m3_s2", kEarthMu, Bounds::Positive());
  o.semi_major_axis = r.Number("/orbit/semi_major_axis_m", kEarthRadius + kDefaultAltitude,
                               Bounds::Positive());
  o.eccentricity = r.Number("/orbit/eccentricity", 0.03, Bounds{0.0, std::nullopt, 0.99});
  o.inclination = r.Number("/orbit/inclination_deg", 70.0, Bounds::Closed(0, 180)) * kDegToRad;
  o.raan = r.Number("/orbit/raan_deg", 50.0, Bounds::Closed(-360, 360)) * kDegToRad;
  o.argument_of_perigee =
      r.Number("/orbit/argument_of_perigee_deg", 80.0, Bounds::Closed(-360, 360)) * kDegToRad;
  o.true_anomaly_at_epoch =
      r.Number("/orbit/true_anomaly_deg", 0.0, Bounds::Closed(-360, 360)) * kDegToRad;
  const double perigee = o.semi_major_axis * (1.0 - o.eccentricity);
  if (perigee <= kEarthRadius) {
    r.AddIssue("/orbit", "perigee radius " + std::to_string(perigee) +
                             " m is inside the Earth (radius 6378137 m)");
  }
  return o;
}

dynamics::DebrisModel ReadDebris(StudyReader& r) {
  dynamics::DebrisModel d;
  // Either principal moments or the cylinder ratio k of MODEL.md: I_D = diag(k·Izz, k·Izz, Izz).
  const bool has_inertia = r.Has("/debris/inertia_kg_m2");
  const bool has_ratio = r.Has("/debris/inertia_ratio");
  if (has_inertia && has_ratio) {
    r.AddIssue("/debris/inertia_ratio", "give either inertia_kg_m2 or inertia_ratio, not both");
  }
  if (has_ratio) {
    const double k = r.Number("/debris/inertia_ratio", 1.0, Bounds::Positive());
    const double Izz = r.Number("/debris/axial_inertia_kg_m2", 1.1, Bounds::Positive());
    d.inertia_D = Vector3d(k * Izz, k * Izz, Izz).asDiagonal();
    if (k < 0.5) {
      r.AddIssue("/debris/inertia_ratio", "k = " + std::to_string(k) + " < 0.5 violates the "
                                          "triangle inequality of a rigid body (2·k·Izz ≥ Izz)");
    }
  } else {
    d.inertia_D = r.Inertia("/debris/inertia_kg_m2", 1.1 * Matrix3d::Identity(), true);
  }
  d.grip_D = r.Vector3("/debris/grip_point_m", Vector3d(1, 0, 1));
  return d;
}

dynamics::ChaserModel ReadChaser(StudyReader& r) {
  dynamics::ChaserModel c;
  c.mass = r.Number("/chaser/mass_kg", 50.0, Bounds::Positive());
  c.inertia_C = r.Inertia("/chaser/inertia_kg_m2", 2.2 * Matrix3d::Identity(), false);
  c.grip_C = r.Vector3("/chaser/grip_point_m", Vector3d(1, 1, 0));
  c.thrust_offset_C = ReadOffset(r, "/chaser/misalignment", 2.0, Vector3d(1, 1, 1));
  return c;
}

dynamics::ActuatorLimits ReadLimits(StudyReader& r) {
  dynamics::ActuatorLimits l;
  l.wheel_momentum = r.OptionalNumber("/actuators/wheel_momentum_max_Nms", Bounds::Positive());
  l.envelope = r.Choice("/actuators/envelope", "ball", {"ball", "box"}) == "box"
                   ? dynamics::WheelEnvelope::kBox
                   : dynamics::WheelEnvelope::kBall;
  l.wheel_torque = r.OptionalNumber("/actuators/wheel_torque_max_Nm", Bounds::Positive());
  l.thrust_per_axis = r.OptionalNumber("/actuators/thrust_max_N", Bounds::Positive());
  return l;
}

InitialConditions ReadInitial(StudyReader& r) {
  InitialConditions ic;
  ic.q_DO = r.UnitQuaternion("/debris/attitude_q_DO", math::IdentityQuaternion());
  ic.w_DI_D = Degrees(r.Vector3("/debris/spin_deg_s", Vector3d(10, -10, 20)));
  ic.q_CD = r.UnitQuaternion("/initial/attitude_q_CD", math::IdentityQuaternion());
  ic.w_CI_C = Degrees(r.Vector3("/initial/chaser_rate_deg_s", Vector3d::Zero()));
  ic.h_w_C = r.Vector3("/initial/wheel_momentum_Nms", Vector3d::Zero());
  ic.r_CD_O = r.Vector3("/initial/position_m", Vector3d(50, 27, 100));
  ic.v_CD_O = r.Vector3("/initial/velocity_m_s", Vector3d(0, -2, 0));
  return ic;
}

ControlSpec ReadControl(StudyReader& r, const dynamics::ChaserModel& chaser) {
  ControlSpec c;
  const std::string mode = r.Choice("/control/mode", "sdre", {"none", "constant", "sdre"});
  c.mode = mode == "none" ? ControlMode::kNone
           : mode == "constant" ? ControlMode::kConstant
                                : ControlMode::kSdre;
  if (c.mode == ControlMode::kConstant) {
    c.constant_tau_w_C = r.Vector3("/control/constant/wheel_torque_C_Nm", Vector3d::Zero());
    c.constant_F_O = r.Vector3("/control/constant/thrust_O_N", Vector3d::Zero());
  } else if (r.Has("/control/constant")) {
    r.AddIssue("/control/constant", "only meaningful with \"mode\": \"constant\"");
  }
  if (c.mode == ControlMode::kSdre) {
    control::SdreSettings& s = c.sdre;
    const double r_wheel = r.Number("/control/sdre/R_wheel", 150.0, Bounds::Positive());
    const double r_thrust =
        r.Number("/control/sdre/R_thrust", control::kDefaultThrustWeight, Bounds::Positive());
    s.R.setZero();
    s.R.diagonal() << r_wheel, r_wheel, r_wheel, r_thrust, r_thrust, r_thrust;
    s.Q.setIdentity();
    if (r.Has("/control/sdre/Q_diagonal")) {
      const nlohmann::json& q = r.document().at(nlohmann::json::json_pointer("/control/sdre/Q_diagonal"));
      if (!q.is_array() || q.size() != 12) {
        r.AddIssue("/control/sdre/Q_diagonal", "expected 12 non-negative numbers");
      } else {
        for (int i = 0; i < 12; ++i) {
          s.Q(i, i) = r.Number("/control/sdre/Q_diagonal/" + std::to_string(i), 1.0,
                               Bounds::NonNegative());
        }
      }
    } else {
      r.resolved()[nlohmann::json::json_pointer("/control/sdre/Q_diagonal")] =
          std::vector<double>(12, 1.0);
    }
    s.feedforward = r.Boolean("/control/sdre/feedforward", true);
    s.coupled_input = r.Boolean("/control/sdre/coupled_input", true);
    // By default the controller believes in the true misalignment (the paper's assumption).
    const double true_mm = chaser.thrust_offset_C.norm() * 1e3;
    const Vector3d true_dir =
        true_mm > 0 ? Vector3d(chaser.thrust_offset_C.normalized()) : Vector3d(1, 1, 1);
    s.assumed_thrust_offset_C = ReadOffset(r, "/control/sdre/assumed_misalignment", true_mm, true_dir);
  } else if (r.Has("/control/sdre")) {
    r.AddIssue("/control/sdre", "only meaningful with \"mode\": \"sdre\"");
  }
  return c;
}

sim::SimulationSettings ReadSettings(StudyReader& r, const dynamics::OrbitElements& orbit) {
  sim::SimulationSettings s;
  const double rate_hz = r.Number("/control/rate_hz", 10.0, Bounds::Positive());
  s.control_period = 1.0 / rate_hz;
  if (r.Has("/simulation/duration_orbits")) {
    if (r.Has("/simulation/duration_s")) {
      r.AddIssue("/simulation/duration_orbits", "give either duration_s or duration_orbits, not both");
    }
    const double period = 2.0 * kPi * std::sqrt(std::pow(orbit.semi_major_axis, 3) / orbit.mu);
    const double orbits = r.Number("/simulation/duration_orbits", 1.0, Bounds::Positive());
    // Whole control periods only: the run ends on the control grid nearest to the request.
    s.duration = std::round(orbits * period / s.control_period) * s.control_period;
  } else {
    s.duration = r.Number("/simulation/duration_s", 600.0, Bounds::Positive());
  }
  s.integration_substeps =
      static_cast<int>(r.Integer("/simulation/integration_substeps", 1, Bounds::Closed(1, 1000)));
  s.output_step = r.Number("/simulation/output_step_s", 1.0, Bounds::Positive());
  const double ratio = s.output_step / s.control_period;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 1.0 - 1e-9) {
    r.AddIssue("/simulation/output_step_s",
               "must be a whole multiple of the control period 1/rate_hz = " +
                   std::to_string(s.control_period) + " s");
  }
  if (s.duration / s.control_period > 1e8) {
    r.AddIssue("/simulation/duration_s", "more than 1e8 control steps; shorten the run or lower "
                                         "the control rate");
  }
  s.stop_at_capture = r.Boolean("/simulation/stop_at_capture", true);
  s.capture.distance = r.Number("/simulation/capture/distance_m", 0.01, Bounds::Positive());
  s.capture.speed = r.Number("/simulation/capture/speed_m_s", 0.005, Bounds::Positive());
  s.capture.attitude =
      r.Number("/simulation/capture/attitude_deg", 0.5, Bounds::Positive()) * kDegToRad;
  s.capture.rate = r.Number("/simulation/capture/rate_deg_s", 0.05, Bounds::Positive()) * kDegToRad;
  s.capture.dwell = r.Number("/simulation/capture/dwell_s", 5.0, Bounds::NonNegative());
  s.divergence_distance =
      r.Number("/simulation/divergence_distance_m", 1.0e5, Bounds::Positive());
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
  spec.control = ReadControl(r, spec.plant.chaser);
  spec.settings = ReadSettings(r, spec.plant.orbit);
  // The controller's feedforward predicts over the hold it is applied for.
  spec.control.sdre.hold_period = spec.settings.control_period;
  return spec;
}

}  // namespace tumbledock::study
