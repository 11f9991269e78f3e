#pragma once
/// The requirement table and verdict of a feasibility study (kind "feasibility").
///
/// A requirement compares the largest demand of the cases that CAPTURE, over every run of the
/// study (feasibility/evidence.h: nominal, each Monte Carlo case, every search evaluation), with
/// what the mission has. A case that does not capture even with the limits lifted has no wheel
/// size that makes it capture: its demand (which grows with the run's length) is never a
/// requirement. Such cases are counted with their reasons beside each row (NonCaptureSummary) and
/// make the capture-time requirement not_met, so the verdict is infeasible whatever the wheel:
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
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tumbledock::feasibility {

enum class RequirementStatus { kMet, kMarginal, kNotMet, kUnconstrained, kNotEvaluated };
const char* ToString(RequirementStatus status);

enum class Verdict { kFeasible, kMarginal, kInfeasible };
const char* ToString(Verdict verdict);

/// The cases that did not capture (reported beside the requirements, never sized for).
struct NonCaptureSummary {
  /// Labels listed, largest wheel-momentum demand first: enough to find the cases, short enough
  /// to read in a table cell.
  static constexpr std::size_t kWorstListed = 3;
  long count = 0;
  std::map<std::string, long> reasons;  ///< reason (evidence.h NotCapturedReason) → cases
  std::map<std::string, long> exceeds;  ///< requirement name → cases whose demand exceeds it
  std::vector<std::string> worst;       ///< at most kWorstListed labels
  /// diagnosis reason (EvidenceRecord::diagnosis_reason; "unknown" when a record has none) →
  /// cases: why they did not capture, beside the status-based `reasons`.
  std::map<std::string, long> diagnoses;
  /// "time limit (errors still shrinking): 83 % of non-capturing cases (5 of 6); ..."; "" when
  /// none (analysis::ReasonShareText).
  std::string DiagnosisText() const;
  /// "6 cases did not capture (time limit: 6; worst: montecarlo case 9, ...)"; "" when none.
  /// (Unchanged by the diagnosis, which has its own DiagnosisText and JSON keys.)
  std::string Text() const;
  nlohmann::json ToJson() const;
};

/// The largest demand seen so far, and the case that set it.
class Requirement {
 public:
  Requirement(std::string name, std::string unit, std::string description,
              std::optional<double> available);

  /// A case's demand (ignored when not finite: a failed run has no demand to report).
  void Observe(double demand, const std::string& case_label);
  /// A case whose demand is unbounded (capture time of a run that never captured).
  void ObserveUnbounded(const std::string& case_label, const std::string& why);

  /// The non-capturing cases of the evidence, reported with this row (ToJson: not_captured and
  /// the summary sentence). Does not change the row's status.
  void NoteNotCaptured(const NonCaptureSummary& summary) { not_captured_ = summary; }
  /// "largest captured demand 7.1 N·m·s, set by montecarlo case 3; 6 cases did not capture
  /// (time limit: 6; ...)".
  std::string Summary() const;

  /// (available − required)/available; none when unconstrained, not evaluated or unbounded.
  std::optional<double> Margin() const;
  RequirementStatus Status(double margin_required) const;

  const std::string& name() const { return name_; }
  std::optional<double> required() const { return required_; }
  std::optional<double> available() const { return available_; }
  bool unbounded() const { return unbounded_; }
  const std::string& set_by() const { return set_by_; }
  long observations() const { return observations_; }

  /// {name, description, unit, required, available, margin, status, set_by, observations,
  /// demand_of, summary, not_captured}.
  nlohmann::json ToJson(double margin_required) const;

 private:
  std::string name_, unit_, description_;
  std::optional<double> available_;
  std::optional<double> required_;
  bool unbounded_ = false;
  std::string set_by_;
  std::string largest_by_;  ///< the case of the largest finite demand (set_by_ unless unbounded)
  std::string unbounded_why_;
  long observations_ = 0;
  NonCaptureSummary not_captured_;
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
