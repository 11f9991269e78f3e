#include "search/worst_case.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/json_values.h"
#include "search/principal_spin.h"
#include "scenario/case_parameters.h"

namespace tumbledock::search {
namespace {

using nlohmann::json;
using search::SearchShape;

/// Below this norm, v ∈ [−1, 1]³ has no direction (the cube's centre): the base one is kept.
constexpr double kDegenerateDirection = 1e-9;

bool IsFailure(const std::string& status) {
  return status == "riccati_failure" || status == "diverged";
}

scenario::CaseParameters CaseAt(const UncertainSet& set, const std::vector<double>& x) {
  if (static_cast<int>(x.size()) != set.Dimensions()) {
    throw std::invalid_argument("a point of the uncertain set needs " +
                                std::to_string(set.Dimensions()) + " coordinates, got " +
                                std::to_string(x.size()));
  }
  scenario::CaseParameters c;
  std::size_t k = 0;
  for (const SearchParameter& p : set.parameters) {
    if (!p.Searched()) {
      c.values.push_back({p.name, p.fixed});
      continue;
    }
    if (p.shape == SearchShape::kScalar) {
      c.values.push_back({p.name, {x[k]}});
      k += 1;
      continue;
    }
    const Vector3d v(x[k], x[k + 1], x[k + 2]);
    k += 3;
    if (p.shape == SearchShape::kDirection) {
      if (v.norm() < kDegenerateDirection) continue;  // the base spec's direction is kept
      const Vector3d u = v.normalized();
      c.values.push_back({p.name, {u.x(), u.y(), u.z()}});
    } else {
      c.values.push_back({p.name, {v.x(), v.y(), v.z()}});
    }
  }
  return c;
}

}  // namespace

json PointOutcome::ToJson() const {
  return json{{"parameters", parameters},
              {"status", status},
              {"message", message},
              {"peak_demanded_wheel_momentum", peak_demanded_wheel_momentum},
              {"wheel_momentum_limit", analysis::ValueOrNull(wheel_momentum_limit)},
              {"saturated", saturated},
              {"runaway", runaway},
              {"saturation_time", saturated ? json(saturation_time) : json(nullptr)},
              {"captured", captured},
              {"capture_time", captured ? json(capture_time) : json(nullptr)},
              {"peak_wheel_torque", peak_wheel_torque},
              {"end_time", end_time},
              {"diagnosis_reason", diagnosis_reason}};
}

PointOutcome PointOutcome::FromJson(const json& j) {
  PointOutcome p;
  p.parameters = j.value("parameters", json::object());
  p.status = j.value("status", "");
  p.message = j.value("message", "");
  p.peak_demanded_wheel_momentum = j.value("peak_demanded_wheel_momentum", 0.0);
  if (j.contains("wheel_momentum_limit") && j["wheel_momentum_limit"].is_number()) {
    p.wheel_momentum_limit = j["wheel_momentum_limit"].get<double>();
  }
  p.saturated = j.value("saturated", false);
  p.runaway = j.value("runaway", false);
  p.saturation_time = j["saturation_time"].is_number() ? j["saturation_time"].get<double>() : 0.0;
  p.captured = j.value("captured", false);
  p.capture_time = j["capture_time"].is_number() ? j["capture_time"].get<double>() : 0.0;
  p.peak_wheel_torque = j.value("peak_wheel_torque", 0.0);
  p.end_time = j.value("end_time", 0.0);
  p.diagnosis_reason = j.value("diagnosis_reason", "");
  return p;
}

Box SearchBox(const UncertainSet& set) {
  Box box;
  for (const SearchParameter& p : set.parameters) {
    if (!p.Searched()) continue;
    if (p.shape == SearchShape::kDirection) {
      for (int i = 0; i < 3; ++i) {
        box.lower.push_back(-1.0);
        box.upper.push_back(1.0);
      }
      continue;
    }
    const std::size_t size = p.shape == SearchShape::kScalar ? 1 : 3;
    if (p.lower.size() != size || p.upper.size() != size) {
      throw std::invalid_argument(p.name + ": bounds need " + std::to_string(size) + " values");
    }
    for (std::size_t i = 0; i < size; ++i) {
      if (!(p.lower[i] < p.upper[i])) {
        throw std::invalid_argument(p.name + ": lower bound " + std::to_string(p.lower[i]) +
                                    " is not below the upper bound " + std::to_string(p.upper[i]));
      }
      box.lower.push_back(p.lower[i]);
      box.upper.push_back(p.upper[i]);
    }
  }
  if (box.lower.empty()) {
    throw std::invalid_argument("the uncertain set is empty: nothing to search");
  }
  return box;
}

json ParametersAt(const UncertainSet& set, const std::vector<double>& x) {
  const scenario::CaseParameters c = CaseAt(set, x);
  json j = json::object();
  for (const SearchParameter& p : set.parameters) j[p.name] = "base";  // degenerate direction
  for (const scenario::NamedValue& v : c.values) {
    j[v.name] = v.value.size() == 1 ? json(v.value[0]) : json(v.value);
  }
  return j;
}

scenario::SimulationSpec SpecAt(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const std::vector<double>& x, bool assumed_misalignment_follows_true) {
  return scenario::ApplyCaseParameters(base, CaseAt(set, x), assumed_misalignment_follows_true);
}

PointOutcome EvaluatePoint(const scenario::SimulationSpec& base, const UncertainSet& set,
                           const std::vector<double>& x, const WorstCaseSettings& settings) {
  scenario::SimulationSpec spec = SpecAt(base, set, x, settings.assumed_misalignment_follows_true);
  // The envelope lifted (see the header): one run gives the demand and the saturation time.
  const std::optional<double> H_max = spec.plant.limits.wheel_momentum;
  spec.plant.limits.wheel_momentum.reset();
  spec.settings.wheel_momentum_threshold = H_max;
  std::optional<double> cap = settings.runaway_wheel_momentum;
  if (!cap && H_max) cap = settings.runaway_factor * *H_max;
  std::optional<double> stop = settings.stop_above_wheel_momentum;
  if (cap && (!stop || *cap < *stop)) stop = cap;
  spec.settings.stop_above_wheel_momentum = stop;
  const sim::RunMetrics m = scenario::RunCase(spec).metrics;

  PointOutcome p;
  p.parameters = ParametersAt(set, x);
  p.status = sim::ToString(m.status);
  p.message = m.message;
  const bool box = spec.plant.limits.envelope == dynamics::WheelEnvelope::kBox;
  p.peak_demanded_wheel_momentum = box ? m.peak_wheel_momentum_per_wheel : m.peak_wheel_momentum;
  if (cap && m.status == sim::RunStatus::kStoppedAboveWheelMomentum &&
      p.peak_demanded_wheel_momentum > *cap) {
    p.runaway = true;
    p.peak_demanded_wheel_momentum = *cap;  // min(peak, cap): see the header
  }
  p.wheel_momentum_limit = H_max;
  p.saturated = H_max.has_value() && m.threshold_exceeded;
  p.saturation_time = m.threshold_time;
  p.captured = m.captured;
  p.capture_time = m.capture_time;
  p.peak_wheel_torque = m.peak_wheel_torque;
  p.end_time = m.end_time;
  p.diagnosis_reason = sim::ToString(m.diagnosis.reason);
  return p;
}

namespace {

/// What a point's outcome depends on besides x and the base spec (EvaluatePoint): the set with
/// its fixed values and the settings that shape a run — the restart journal's objective identity.
std::string ObjectiveIdentity(const UncertainSet& set, const WorstCaseSettings& settings) {
  json parameters = json::array();
  for (const SearchParameter& p : set.parameters) {
    parameters.push_back({p.name, static_cast<int>(p.shape), p.lower, p.upper, p.fixed});
  }
  const auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  return json{{"worst_case", parameters},
              {"stop_above", optional(settings.stop_above_wheel_momentum)},
              {"runaway", optional(settings.runaway_wheel_momentum)},
              {"runaway_factor", settings.runaway_factor},
              {"stop_at_first_saturation", settings.stop_at_first_saturation},
              {"assumed_follows_true", settings.assumed_misalignment_follows_true}}
      .dump();
}

}  // namespace

WorstCaseResult FindWorstCase(const scenario::SimulationSpec& base, const UncertainSet& set,
                              const WorstCaseSettings& settings, std::uint64_t seed, int threads,
                              const Progress& progress) {
  const Box box = SearchBox(set);
  const Objective objective = [&](const std::vector<double>& x) {
    const PointOutcome p = EvaluatePoint(base, set, x, settings);
    ObjectiveValue v;
    v.failed = IsFailure(p.status);
    v.value = std::isfinite(p.peak_demanded_wheel_momentum) ? p.peak_demanded_wheel_momentum
                                                            : kFailedRunObjective;
    if (p.runaway) v.value = RunawayObjective(p.peak_demanded_wheel_momentum, p.end_time,
                                              base.settings.duration);
    v.detail = p.ToJson();
    if (settings.stop_at_first_saturation && p.saturated) {
      v.stop = true;
      v.detail["stop_message"] = "a saturating point was found";
    }
    return v;
  };
  OptimiseOptions o;
  o.settings = settings.optimiser;
  o.maximise = true;
  o.seed = seed;
  o.threads = threads;
  o.failure_value = kFailedRunObjective;
  o.warm_starts = settings.warm_starts;
  if (!settings.warm_starts.empty()) o.initial_x = settings.warm_starts.front();
  // The best points with the spin moved onto a principal axis (search/principal_spin.h).
  o.projections = PrincipalSpinProjections(base, set);
  o.cache = settings.cache;
  if (o.cache != nullptr) o.identity = ObjectiveIdentity(set, settings);

  WorstCaseResult r;
  r.search = Optimise(objective, box, o, progress);
  r.x = r.search.x;
  for (const Evaluation& e : r.search.history) {
    if (e.x == r.x) {
      r.worst = PointOutcome::FromJson(e.detail);
      break;
    }
  }
  r.parameters = r.worst.parameters;
  r.peak_demanded_wheel_momentum = r.worst.peak_demanded_wheel_momentum;
  r.saturated = r.worst.saturated;
  r.evaluations = r.search.evaluations;
  r.stop_reason = r.search.stop_reason;
  if (!r.search.random.empty()) {
    for (const Evaluation& e : r.search.random) {
      if (e.x == r.search.random_best_x) {
        r.random_worst = PointOutcome::FromJson(e.detail);
        break;
      }
    }
  }
  return r;
}

long WorstCaseCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                      const WorstCaseSettings& settings, long more_warm_starts) {
  return EvaluationCeiling(settings.optimiser,
                           static_cast<long>(settings.warm_starts.size()) + more_warm_starts,
                           static_cast<long>(PrincipalSpinProjections(base, set).size()));
}

double RunawayObjective(double cap, double time_at_cap, double duration) {
  const double early = duration > 0.0 ? std::clamp(1.0 - time_at_cap / duration, 0.0, 1.0) : 0.0;
  return cap * (1.0 + early);
}

double PhysicalLowerBound(const Matrix3d& I_C, double spin) {
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(I_C, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff() * std::abs(spin);
}

}  // namespace tumbledock::search
