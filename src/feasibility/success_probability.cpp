#include "feasibility/success_probability.h"

#include "analysis/statistics.h"
#include "core/format.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

constexpr double kConfidence = 0.95;

/// A known demand above a given capacity (with the rounding slack); an unknown demand against a
/// given capacity is reported by the caller as demand_unknown.
bool Above(double demand, double capacity) {
  return demand > capacity * (1.0 + kCapacityTolerance);
}

constexpr char kDefinition[] =
    "the fraction of the Monte Carlo cases (the campaign's distributions, not the worst-case set) "
    "that capture within capture_time_max with every demand within the mission's capacity "
    "(wheel momentum in the envelope's measure, wheel torque, thrust per axis, delta-v when "
    "budgeted); the parts run with the limits lifted, so the peaks are demands. A case that "
    "errored or failed numerically is a failure. 95 % Clopper–Pearson interval";

}  // namespace

std::vector<std::string> FailureCauses(const EvidenceRecord& r, const Capacities& c) {
  std::vector<std::string> causes;
  if (r.status == "error") return {kCauseError};  // no metrics: nothing else is known
  if (r.numerical_failure) causes.push_back(kCauseNumerical);
  if (!r.captured) {
    causes.push_back(kCauseNotCaptured);
  } else if (c.capture_time && (!r.capture_time || Above(*r.capture_time, *c.capture_time))) {
    causes.push_back(kCauseCaptureTime);
  }
  const std::pair<const char*, std::pair<std::optional<double>, std::optional<double>>> checks[] = {
      {"wheel_momentum", {r.peak_wheel_momentum, c.wheel_momentum}},
      {"wheel_torque", {r.peak_wheel_torque, c.wheel_torque}},
      {"thrust_per_axis", {r.peak_thrust, c.thrust_per_axis}},
      {"delta_v", {r.delta_v, c.delta_v}}};
  bool unknown = false;
  for (const auto& [name, values] : checks) {
    const auto& [demand, capacity] = values;
    if (!capacity) continue;
    if (!demand)
      unknown = true;
    else if (Above(*demand, *capacity))
      causes.push_back(name);
  }
  if (unknown) causes.push_back(kCauseUnknownDemand);
  return causes;
}

SuccessProbability EstimateSuccessProbability(const std::vector<EvidenceRecord>& evidence,
                                              const std::string& source, const Capacities& c,
                                              bool part_ran, const std::string& why_not) {
  SuccessProbability p;
  p.source = source;
  if (!part_ran) {
    p.reason = why_not;
    return p;
  }
  for (const EvidenceRecord& r : evidence) {
    if (r.source != source) continue;
    ++p.cases;
    const std::vector<std::string> causes = FailureCauses(r, c);
    if (causes.empty()) ++p.successes;
    for (const std::string& cause : causes) ++p.failures_by_cause[cause];
  }
  if (p.cases == 0) {
    p.reason = "the " + source + " part produced no cases";
    return p;
  }
  const analysis::ProportionInterval i =
      analysis::ClopperPearson(p.successes, p.cases, 1.0 - kConfidence);
  p.available = true;
  p.estimate = i.estimate;
  p.lower_95 = i.lower;
  p.upper_95 = i.upper;
  return p;
}

json SuccessProbability::ToJson() const {
  json causes = json::object();
  for (const auto& [cause, n] : failures_by_cause) causes[cause] = n;
  json j{{"estimate", available ? json(estimate) : json(nullptr)},
         {"lower_95", available ? json(lower_95) : json(nullptr)},
         {"upper_95", available ? json(upper_95) : json(nullptr)},
         {"successes", successes},
         {"cases", cases},
         {"failures", Failures()},
         {"confidence", kConfidence},
         {"method", "clopper_pearson"},
         {"source", source},
         {"definition", kDefinition},
         {"failures_by_cause", causes}};
  if (!available) j["reason"] = reason;
  return j;
}

std::string SuccessProbabilityText(const SuccessProbability& p) {
  if (!p.available) return "P(success) not estimated (" + p.reason + ")";
  return FormatNumbers("P(success) = %.2f [%.2f, %.2f]", p.estimate, p.lower_95, p.upper_95) +
         " over " + std::to_string(p.cases) + " Monte Carlo cases";
}

}  // namespace tumbledock::feasibility
