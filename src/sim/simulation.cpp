#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "math/rk4.h"
#include "math/rotation.h"

namespace tumbledock::sim {
namespace {

using dynamics::ActuatorCommand;
using dynamics::PlantState;
using dynamics::PlantVector;

// Control instants and output instants are compared on the integer step grid, so no
// floating-point accumulation decides whether a sample is written.
long StepsPer(double interval, double step) {
  return std::max(1L, std::lround(interval / step));
}

struct Errors {
  double distance, speed, attitude, rate;
};

Errors ErrorsOf(const TrajectorySample& s) {
  return Errors{s.points.r_pts_O.norm(), s.points.v_pts_O.norm(), math::RotationAngle(s.q_CD),
                s.w_CD_D.norm()};
}

bool WithinTolerances(const Errors& e, const CaptureTolerances& tol) {
  return e.distance <= tol.distance && e.speed <= tol.speed && e.attitude <= tol.attitude &&
         e.rate <= tol.rate;
}

TrajectorySample SampleAt(const dynamics::Plant& plant, double t, const PlantState& state,
                          const ActuatorCommand& command) {
  TrajectorySample s;
  s.t = t;
  s.state = state;
  RelativeAttitude(state, &s.q_CD, &s.w_CD_D);
  s.points = plant.DockingPointsAt(t, state);
  s.command = command;
  return s;
}

void Renormalise(PlantVector* x) {
  x->segment<4>(0).normalize();  // q_DI
  x->segment<4>(7).normalize();  // q_CI
}

}  // namespace

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kNotCaptured: return "not_captured";
    case RunStatus::kRiccatiFailure: return "riccati_failure";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kStoppedAboveWheelMomentum: return "stopped_above_wheel_momentum";
  }
  return "unknown";
}

void RelativeAttitude(const PlantState& state, Vector4d* q_CD, Vector3d* w_CD_D) {
  const Vector4d q = dynamics::RelativeAttitude_CD(state);
  *q_CD = q(3) < 0.0 ? Vector4d(-q) : q;  // q and −q are one attitude: report q4 ≥ 0
  *w_CD_D = dynamics::RelativeRate_CD_D(state);
}

RunMetrics Simulate(const dynamics::Plant& plant, const PlantState& initial,
                    const ControlLaw& law, const SimulationSettings& settings,
                    const TrajectoryObserver& observer) {
  const dynamics::ActuatorLimits& limits = plant.model().limits;
  const double mass = plant.model().chaser.mass;
  const double Tc = settings.control_period;
  const double h = Tc / settings.integration_substeps;
  const long total_steps = std::lround(settings.duration / Tc);
  const long output_every = StepsPer(settings.output_step, Tc);
  const long dwell_steps = std::lround(settings.capture.dwell / Tc);

  RunMetrics m;
  PlantVector x = initial.Pack();
  long within_since = -1;  // control step at which the tolerances started to hold
  ActuatorCommand applied;

  // The envelope's measure of h_w (the quantity a threshold or early stop is compared with).
  const bool box = limits.envelope == dynamics::WheelEnvelope::kBox;
  auto envelope_measure = [box](const Vector3d& h_w) {
    return box ? h_w.cwiseAbs().maxCoeff() : h_w.norm();
  };
  bool stopped_above = false;
  double stop_time = 0.0;
  auto update_momentum = [&](const Vector3d& h_w, double t) {
    m.peak_wheel_momentum = std::max(m.peak_wheel_momentum, h_w.norm());
    m.peak_wheel_momentum_axes = m.peak_wheel_momentum_axes.cwiseMax(h_w.cwiseAbs());
    const double measure = envelope_measure(h_w);
    if (settings.wheel_momentum_threshold && !m.threshold_exceeded &&
        measure > *settings.wheel_momentum_threshold) {
      m.threshold_exceeded = true;
      m.threshold_time = t;
    }
    if (settings.stop_above_wheel_momentum && measure > *settings.stop_above_wheel_momentum) {
      if (!stopped_above) stop_time = t;
      stopped_above = true;
    }
  };

  for (long k = 0;; ++k) {
    const double t = k * Tc;
    const PlantState state = PlantState::Unpack(x);
    update_momentum(state.h_w_C, t);

    // Events at t_k: divergence, capture, time limit.
    const TrajectorySample sample = SampleAt(plant, t, state, applied);
    const Errors e = ErrorsOf(sample);
    if (!x.allFinite() || e.distance > settings.divergence_distance) {
      m.status = RunStatus::kDiverged;
      m.message = !x.allFinite() ? "state became non-finite at t = " + std::to_string(t) + " s"
                                 : "grip distance exceeded the divergence limit at t = " +
                                       std::to_string(t) + " s";
      m.end_time = t;
      break;
    }
    if (WithinTolerances(e, settings.capture)) {
      if (within_since < 0) within_since = k;
      if (!m.captured && k - within_since >= dwell_steps) {
        m.captured = true;
        m.capture_time = within_since * Tc;
      }
    } else {
      within_since = -1;
    }
    m.final_distance = e.distance;
    m.final_speed = e.speed;
    m.final_attitude_error = e.attitude;
    m.final_rate_error = e.rate;
    m.final_wheel_momentum_C = state.h_w_C;
    m.end_time = t;

    const bool done = k >= total_steps || (m.captured && settings.stop_at_capture);
    if (law) {
      const control::ControlStep step = law(t, state);
      if (step.care_status != riccati::CareStatus::kSuccess) ++m.riccati_failures;
      if (step.care_fell_back) ++m.riccati_fallbacks;
      if (step.care_warm_start_rejected) ++m.riccati_warm_start_rejections;
      m.max_riccati_residual = std::max(m.max_riccati_residual, step.care_relative_residual);
      applied = dynamics::ApplyCommandLimits(step.command, limits);
    }
    if (observer && (k % output_every == 0 || done)) {
      observer(SampleAt(plant, t, state, applied));
    }
    if (done) break;

    // Metrics of the command held over [t_k, t_k + T_c].
    m.delta_v += applied.F_C.norm() / mass * Tc;
    m.peak_thrust = std::max(m.peak_thrust, applied.F_C.cwiseAbs().maxCoeff());
    m.peak_wheel_torque = std::max(m.peak_wheel_torque, applied.tau_w_C.cwiseAbs().maxCoeff());
    ++m.control_steps;

    auto f = [&](double tau, const PlantVector& y) { return plant.Derivative(tau, y, applied); };
    for (int s = 0; s < settings.integration_substeps; ++s) {
      const double ts = t + s * h;
      x = math::Rk4Step(f, ts, x, h);
      Renormalise(&x);
      Vector3d h_w = x.segment<3>(14);
      if (dynamics::ClampToEnvelope(&h_w, limits)) {
        if (!m.saturated) {
          m.saturated = true;
          m.saturation_time = ts + h;
        }
        x.segment<3>(14) = h_w;
      }
      update_momentum(h_w, ts + h);
      if (stopped_above) break;
    }
    if (stopped_above) {
      const PlantState end = PlantState::Unpack(x);
      m.status = RunStatus::kStoppedAboveWheelMomentum;
      m.message = "wheel momentum exceeded " + std::to_string(*settings.stop_above_wheel_momentum) +
                  " N·m·s (early stop)";
      m.end_time = stop_time;
      m.final_wheel_momentum_C = end.h_w_C;
      break;
    }
  }

  m.peak_wheel_momentum_per_wheel = m.peak_wheel_momentum_axes.maxCoeff();
  if (m.status != RunStatus::kDiverged && m.status != RunStatus::kStoppedAboveWheelMomentum) {
    if (m.riccati_failures > 0 && !m.captured) {
      m.status = RunStatus::kRiccatiFailure;
      m.message = std::to_string(m.riccati_failures) + " control steps without a stabilising "
                  "Riccati solution";
    } else if (m.captured) {
      m.status = RunStatus::kOk;
    } else if (!law) {
      m.status = RunStatus::kOk;  // an open-loop run has nothing to capture
      m.message = "uncontrolled run: capture not attempted";
    } else {
      m.status = RunStatus::kNotCaptured;
      m.message = "capture tolerances not held by the time limit";
    }
  }
  return m;
}

}  // namespace tumbledock::sim
