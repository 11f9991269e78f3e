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

// The approach metrics of RunMetrics (header): running maxima and integrals, copied whole when a
// dwell starts so that a confirmed capture reports them as they were at its capture time.
struct Approach {
  double peak_wheel_momentum = 0.0;                        // [N·m·s]
  Vector3d peak_wheel_momentum_axes = Vector3d::Zero();    // [N·m·s]
  bool saturated = false;
  double saturation_time = 0.0;                            // [s]
  bool threshold_exceeded = false;
  double threshold_time = 0.0;                             // [s]
  double delta_v = 0.0;                                    // [m/s]
  double peak_wheel_torque = 0.0;                          // [N·m]
  double peak_thrust = 0.0;                                // [N]
  LimitActivity limits;                                    // the diagnosis' step counters
};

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
  // The run's controller memory (ControlLaw): the step of the previous control instant.
  control::ControlStep previous;
  bool have_previous = false;

  // Approach metrics (see the header): `running` covers [0, t] so far; `at_dwell_start` is its
  // copy at t_{within_since} while a dwell is in progress (the candidate capture time); at capture
  // it becomes the reported value and `running` goes on unreported (only its post-capture
  // momentum peak is kept).
  Approach running;
  std::optional<Approach> at_dwell_start;
  double dwell_peak = 0.0;  // max |h_w| over samples with t > t_{within_since}
  // The errors' recent maxima for the diagnosis' trend (fixed memory, every control instant).
  TailMaxima error_maxima;

  // The envelope's measure of h_w (the quantity a threshold or early stop is compared with).
  const bool box = limits.envelope == dynamics::WheelEnvelope::kBox;
  auto envelope_measure = [box](const Vector3d& h_w) {
    return box ? h_w.cwiseAbs().maxCoeff() : h_w.norm();
  };
  // Early stop. A crossing before the candidate capture time stops the run at once; one inside a
  // dwell is pending until the dwell's outcome is known: the dwell completes → the run captured
  // below the limit and the crossing belongs to the hold (ignored); the tolerances break → the
  // crossing was part of the approach and the run stops, reporting the metrics as they were at
  // the crossing. After capture crossings are ignored.
  bool stop_pending = false;
  double stop_time = 0.0;
  Approach at_stop;
  Vector3d h_w_at_stop = Vector3d::Zero();
  auto update_momentum = [&](const Vector3d& h_w, double t) {
    running.peak_wheel_momentum = std::max(running.peak_wheel_momentum, h_w.norm());
    running.peak_wheel_momentum_axes = running.peak_wheel_momentum_axes.cwiseMax(h_w.cwiseAbs());
    if (within_since >= 0 && t > within_since * Tc) dwell_peak = std::max(dwell_peak, h_w.norm());
    if (m.captured) {
      m.post_capture_peak_wheel_momentum = std::max(m.post_capture_peak_wheel_momentum, h_w.norm());
      return;
    }
    const double measure = envelope_measure(h_w);
    if (settings.wheel_momentum_threshold && !running.threshold_exceeded &&
        measure > *settings.wheel_momentum_threshold) {
      running.threshold_exceeded = true;
      running.threshold_time = t;
    }
    if (!stop_pending && settings.stop_above_wheel_momentum &&
        measure > *settings.stop_above_wheel_momentum) {
      stop_pending = true;
      stop_time = t;
      at_stop = running;
      h_w_at_stop = h_w;
    }
  };
  // The run ends at the pending stop: the approach metrics as they were at the crossing.
  auto stop_now = [&]() {
    m.status = RunStatus::kStoppedAboveWheelMomentum;
    m.message = "wheel momentum exceeded " + std::to_string(*settings.stop_above_wheel_momentum) +
                " N·m·s (early stop)";
    m.end_time = stop_time;
    m.final_wheel_momentum_C = h_w_at_stop;
    running = at_stop;
  };
  // Whether the pending crossing lies after the candidate capture time t_{within_since}.
  const auto deferred = [&]() {
    return within_since >= 0 && !m.captured && stop_time > within_since * Tc;
  };

  for (long k = 0;; ++k) {
    const double t = k * Tc;
    const PlantState state = PlantState::Unpack(x);
    update_momentum(state.h_w_C, t);

    // Events at t_k: divergence, capture, time limit.
    const TrajectorySample sample = SampleAt(plant, t, state, applied);
    const Errors e = ErrorsOf(sample);
    error_maxima.Add({e.distance, e.speed, e.attitude, e.rate});
    if (!x.allFinite() || e.distance > settings.divergence_distance) {
      m.status = RunStatus::kDiverged;
      m.message = !x.allFinite() ? "state became non-finite at t = " + std::to_string(t) + " s"
                                 : "grip distance exceeded the divergence limit at t = " +
                                       std::to_string(t) + " s";
      m.end_time = t;
      break;
    }
    if (WithinTolerances(e, settings.capture)) {
      if (within_since < 0) {
        within_since = k;
        // Everything up to t_k: the samples at t ≤ t_k and the steps ending at or before t_k.
        at_dwell_start = running;
        dwell_peak = 0.0;
      }
      if (!m.captured && k - within_since >= dwell_steps) {
        m.captured = true;
        m.capture_time = within_since * Tc;
        m.post_capture_peak_wheel_momentum = dwell_peak;
        stop_pending = false;  // a crossing inside the completed dwell belongs to the hold
      }
    } else if (!m.captured) {
      within_since = -1;
      at_dwell_start.reset();
    }
    m.final_distance = e.distance;
    m.final_speed = e.speed;
    m.final_attitude_error = e.attitude;
    m.final_rate_error = e.rate;
    m.final_wheel_momentum_C = state.h_w_C;
    m.end_time = t;
    if (stop_pending && !deferred()) {  // a dwell that carried a pending stop broke
      stop_now();
      break;
    }

    const bool done = k >= total_steps || (m.captured && settings.stop_at_capture);
    if (law) {
      previous = law(t, state, have_previous ? &previous : nullptr);
      have_previous = true;
      const control::ControlStep& step = previous;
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
    running.delta_v += applied.F_C.norm() / mass * Tc;
    running.peak_thrust = std::max(running.peak_thrust, applied.F_C.cwiseAbs().maxCoeff());
    running.peak_wheel_torque =
        std::max(running.peak_wheel_torque, applied.tau_w_C.cwiseAbs().maxCoeff());
    ++m.control_steps;
    if (law) running.limits.ObserveStep(previous, applied);

    auto f = [&](double tau, const PlantVector& y) { return plant.Derivative(tau, y, applied); };
    bool on_envelope = false;  // during this step, at some RK4 step end
    for (int s = 0; s < settings.integration_substeps; ++s) {
      const double ts = t + s * h;
      x = math::Rk4Step(f, ts, x, h);
      Renormalise(&x);
      Vector3d h_w = x.segment<3>(14);
      if (dynamics::ClampToEnvelope(&h_w, limits)) {
        if (!running.saturated) {
          running.saturated = true;
          running.saturation_time = ts + h;
        }
        x.segment<3>(14) = h_w;
        if (!on_envelope) ++running.limits.wheel_momentum_steps;
        on_envelope = true;
      }
      update_momentum(h_w, ts + h);
      if (stop_pending && !deferred()) break;
    }
    if (stop_pending && !deferred()) {
      stop_now();
      break;
    }
  }
  // The time limit (or a divergence) during a dwell that carried a pending stop: the dwell never
  // completed, so the crossing was part of the approach.
  if (stop_pending && !m.captured && m.status != RunStatus::kDiverged &&
      m.status != RunStatus::kStoppedAboveWheelMomentum) {
    stop_now();
  }

  const Approach& reported = m.captured ? *at_dwell_start : running;
  m.peak_wheel_momentum = reported.peak_wheel_momentum;
  m.peak_wheel_momentum_axes = reported.peak_wheel_momentum_axes;
  m.peak_wheel_momentum_per_wheel = reported.peak_wheel_momentum_axes.maxCoeff();
  m.saturated = reported.saturated;
  m.saturation_time = reported.saturation_time;
  m.threshold_exceeded = reported.threshold_exceeded;
  m.threshold_time = reported.threshold_time;
  m.delta_v = reported.delta_v;
  m.peak_wheel_torque = reported.peak_wheel_torque;
  m.peak_thrust = reported.peak_thrust;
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
  RunEnd end = RunEnd::kTimeLimit;
  if (m.captured) end = RunEnd::kCaptured;
  else if (m.status == RunStatus::kDiverged) end = RunEnd::kDiverged;
  else if (m.status == RunStatus::kRiccatiFailure) end = RunEnd::kRiccatiFailure;
  else if (m.status == RunStatus::kStoppedAboveWheelMomentum) end = RunEnd::kStoppedAboveWheelMomentum;
  else if (!law) end = RunEnd::kUncontrolled;
  const CaptureTolerances& tol = settings.capture;
  m.diagnosis = Diagnose(end, m.end_time, reported.limits, error_maxima,
                         {m.final_distance, m.final_speed, m.final_attitude_error, m.final_rate_error},
                         {tol.distance, tol.speed, tol.attitude, tol.rate}, limits);
  return m;
}

}  // namespace tumbledock::sim
