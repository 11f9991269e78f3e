#include "feasibility/requirements.h"

#include <cmath>
#include <sstream>

#include "analysis/diagnosis_json.h"
#include "analysis/json_values.h"

namespace tumbledock::feasibility {

const char* ToString(RequirementStatus status) {
  switch (status) {
    case RequirementStatus::kMet: return "met";
    case RequirementStatus::kMarginal: return "marginal";
    case RequirementStatus::kNotMet: return "not_met";
    case RequirementStatus::kUnconstrained: return "unconstrained";
    case RequirementStatus::kNotEvaluated: return "not_evaluated";
  }
  return "unknown";
}

const char* ToString(Verdict verdict) {
  switch (verdict) {
    case Verdict::kFeasible: return "feasible";
    case Verdict::kMarginal: return "marginal";
    case Verdict::kInfeasible: return "infeasible";
  }
  return "unknown";
}

Requirement::Requirement(std::string name, std::string unit, std::string description,
                         std::optional<double> available)
    : name_(std::move(name)),
      unit_(std::move(unit)),
      description_(std::move(description)),
      available_(available) {}

void Requirement::Observe(double demand, const std::string& case_label) {
  if (!std::isfinite(demand)) return;
  ++observations_;
  // Strictly larger: among equal demands the first case observed (nominal, then case order)
  // sets it, so the table does not depend on anything but the order of the parts.
  if (!required_ || demand > *required_) {
    required_ = demand;
    if (!unbounded_) set_by_ = case_label;
    largest_by_ = case_label;
  }
}

void Requirement::ObserveUnbounded(const std::string& case_label, const std::string& why) {
  ++observations_;
  if (!unbounded_) {
    unbounded_ = true;
    set_by_ = case_label;
    unbounded_why_ = why;
  }
}

std::string NonCaptureSummary::Text() const {
  if (count == 0) return "";
  std::ostringstream o;
  o << count << (count == 1 ? " case did" : " cases did") << " not capture (";
  bool first = true;
  for (const auto& [reason, n] : reasons) {
    o << (first ? "" : "; ") << reason << ": " << n;
    first = false;
  }
  if (!worst.empty()) {
    o << "; largest demand first: ";
    for (std::size_t i = 0; i < worst.size(); ++i) o << (i ? ", " : "") << worst[i];
  }
  o << ")";
  return o.str();
}

std::string NonCaptureSummary::DiagnosisText() const {
  return analysis::ReasonShareText(diagnoses);
}

nlohmann::json NonCaptureSummary::ToJson() const {
  return nlohmann::json{{"count", count},
                        {"reasons", reasons},
                        {"exceeds", exceeds},
                        {"worst", worst},
                        {"diagnoses", analysis::ReasonCountsJson(diagnoses)},
                        {"diagnosis_text", DiagnosisText()}};
}

std::string Requirement::Summary() const {
  std::ostringstream o;
  if (name_ == "capture_time") {
    if (required_) o << "latest capture " << *required_ << " " << unit_ << ", by " << largest_by_;
    else o << "no case captured";
  } else if (required_) {
    o << "largest captured demand " << *required_ << " " << unit_ << ", set by " << largest_by_;
  } else {
    o << "no capturing case reported it";
  }
  if (not_captured_.count > 0) o << "; " << not_captured_.Text();
  return o.str();
}

std::optional<double> Requirement::Margin() const {
  if (!available_ || unbounded_ || !required_) return std::nullopt;
  return (*available_ - *required_) / *available_;
}

RequirementStatus Requirement::Status(double margin_required) const {
  if (unbounded_) return RequirementStatus::kNotMet;
  if (!required_) return RequirementStatus::kNotEvaluated;
  if (!available_) return RequirementStatus::kUnconstrained;
  const double margin = *Margin();
  if (margin < 0.0) return RequirementStatus::kNotMet;
  if (margin < margin_required) return RequirementStatus::kMarginal;
  return RequirementStatus::kMet;
}

nlohmann::json Requirement::ToJson(double margin_required) const {
  using nlohmann::json;
  const std::optional<double> margin = Margin();
  json j{{"name", name_},
         {"description", description_},
         {"unit", unit_},
         {"required", unbounded_ || !required_ ? json(nullptr) : json(*required_)},
         {"available", analysis::ValueOrNull(available_)},
         {"margin", analysis::ValueOrNull(margin)},
         {"status", ToString(Status(margin_required))},
         {"set_by", set_by_},
         {"observations", observations_},
         {"demand_of", "captured cases"},
         {"summary", Summary()},
         {"not_captured", not_captured_.ToJson()}};
  if (unbounded_) j["unbounded"] = unbounded_why_;
  if (unbounded_ && required_) j["largest_finite"] = *required_;
  return j;
}

Assessment Assess(const std::vector<Requirement>& requirements, double margin_required) {
  std::vector<std::string> failing, marginal;
  for (const Requirement& r : requirements) {
    const RequirementStatus s = r.Status(margin_required);
    if (s == RequirementStatus::kNotMet || s == RequirementStatus::kNotEvaluated) {
      failing.push_back(r.name() + " (" + ToString(s) + (r.set_by().empty() ? "" : ", " + r.set_by()) + ")");
    } else if (s == RequirementStatus::kMarginal) {
      marginal.push_back(r.name());
    }
  }
  const auto join = [](const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) out += (i ? "; " : "") + names[i];
    return out;
  };
  std::ostringstream margin_text;
  margin_text << margin_required;
  if (!failing.empty()) return {Verdict::kInfeasible, "not met: " + join(failing)};
  if (!marginal.empty()) {
    return {Verdict::kMarginal,
            "margin below " + margin_text.str() + " (but not negative): " + join(marginal)};
  }
  return {Verdict::kFeasible, "every constrained requirement has margin ≥ " + margin_text.str()};
}

std::string VerdictRules() {
  return "feasible: every constrained requirement has margin ≥ margin_required; marginal: none "
         "is negative but some margin is in [0, margin_required); infeasible: some margin is "
         "negative, some case did not capture, or a requirement could not be evaluated. "
         "Requirements without an available value are reported but not judged.";
}

std::string MarginDefinition() {
  return "(available − required) / available, the fraction of the capacity left over the "
         "largest demand of the cases that capture, over all evaluations of the run (nominal, "
         "Monte Carlo cases, every worst-case and sizing search evaluation); cases that do not "
         "capture are counted separately and make capture_time not met";
}

}  // namespace tumbledock::feasibility
