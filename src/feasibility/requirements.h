#pragma once
/// The requirement table and verdict of a feasibility study (kind "feasibility").
///
/// A requirement compares the largest demand found over every case the study ran (the nominal
/// docking, each Monte Carlo case, the worst-case search's worst point) with what the mission has:
///
///   margin = (available − required) / available        [-], the fraction of capacity left
///
/// (capture time: available = the time allowed; a case that did not capture at all makes the
/// requirement unbounded, margin −∞, reported as null). Status of one requirement, with
/// m_req = margin_required:
///   met          margin ≥ m_req
///   marginal     0 ≤ margin < m_req
///   not_met      margin < 0, or a case that did not capture (capture time)
///   unconstrained  no capacity given (e.g. no delta-v budget): reported, not judged
///   not_evaluated  no case produced the quantity (all failed): judged not_met (unknown demand)
/// Verdict: infeasible if any requirement is not_met or not_evaluated; else marginal if any is
/// marginal; else feasible.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tumbledock::feasibility {

enum class RequirementStatus { kMet, kMarginal, kNotMet, kUnconstrained, kNotEvaluated };
const char* ToString(RequirementStatus status);

enum class Verdict { kFeasible, kMarginal, kInfeasible };
const char* ToString(Verdict verdict);

/// The largest demand seen so far, and the case that set it.
class Requirement {
 public:
  Requirement(std::string name, std::string unit, std::string description,
              std::optional<double> available);

  /// A case's demand (ignored when not finite: a failed run has no demand to report).
  void Observe(double demand, const std::string& case_label);
  /// A case whose demand is unbounded (capture time of a run that never captured).
  void ObserveUnbounded(const std::string& case_label, const std::string& why);

  /// (available − required)/available; none when unconstrained, not evaluated or unbounded.
  std::optional<double> Margin() const;
  RequirementStatus Status(double margin_required) const;

  const std::string& name() const { return name_; }
  std::optional<double> required() const { return required_; }
  std::optional<double> available() const { return available_; }
  bool unbounded() const { return unbounded_; }
  const std::string& set_by() const { return set_by_; }
  long observations() const { return observations_; }

  /// {name, description, unit, required, available, margin, status, set_by, observations}.
  nlohmann::json ToJson(double margin_required) const;

 private:
  std::string name_, unit_, description_;
  std::optional<double> available_;
  std::optional<double> required_;
  bool unbounded_ = false;
  std::string set_by_;
  std::string unbounded_why_;
  long observations_ = 0;
};

/// The verdict of a requirement table (rules above) and a one-line reason naming the
/// requirements that decide it.
struct Assessment {
  Verdict verdict = Verdict::kInfeasible;
  std::string reason;
};
Assessment Assess(const std::vector<Requirement>& requirements, double margin_required);

/// The rules above as text, for report.json and report.html.
std::string VerdictRules();
std::string MarginDefinition();

}  // namespace tumbledock::feasibility
