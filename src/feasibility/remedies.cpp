#include "feasibility/remedies.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/json_values.h"
#include "core/format.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

const Requirement* Row(const RequirementTable& t, const std::string& name) {
  for (const Requirement& r : t.rows) {
    if (r.name() == name) return &r;
  }
  return nullptr;
}

/// With the rows in `addresses` satisfied, is every other requirement met (a marginal one keeps
/// the verdict marginal, so the change alone does not make the mission feasible) and does every
/// case capture? (feasible_after's test.)
bool OthersAllow(const RequirementTable& t, double margin_required,
                 const std::vector<std::string>& addresses) {
  if (t.not_captured.count > 0) return false;
  for (const Requirement& r : t.rows) {
    if (std::find(addresses.begin(), addresses.end(), r.name()) != addresses.end()) continue;
    const RequirementStatus s = r.Status(margin_required);
    if (s != RequirementStatus::kMet && s != RequirementStatus::kUnconstrained) return false;
  }
  return true;
}

void SetFeasibleAfter(const RemedyInputs& in, Remedy* r) {
  if (!r->value) return;
  r->feasible_after =
      r->verified != false && OthersAllow(*in.table, in.margin_required, r->addresses);
}

std::string CheckText(const WheelVerification& v, const std::string& label) {
  std::string text = "re-simulated " + label + " with the wheel at " +
                     FormatNumbers("%g", kExactWheelFactor) + " × (H, τ): ";
  if (v.verified) {
    return text + "captures" +
           (v.capture_time ? FormatNumbers(" at %.1f s", *v.capture_time) : "") +
           FormatNumbers(", peak %.4g N·m·s, no saturation", v.peak_wheel_momentum);
  }
  return text + "NOT verified: " + v.why_not;
}

/// The capacity rows: value = the requirement's largest captured demand.
Remedy CapacityRow(const RemedyInputs& in, const std::string& name, const std::string& unit,
                   const std::string& description, std::optional<double> current) {
  Remedy r;
  r.remedy = name;
  r.unit = unit;
  r.description = description;
  r.current = current;
  r.addresses = {name};
  const Requirement* req = Row(*in.table, name);
  if (req == nullptr || !req->required()) {
    r.reason = "no case that captures produced this demand";
    r.found_by = r.reason;
    return r;
  }
  r.value = req->required();
  r.value_with_margin = *r.value / (1.0 - in.margin_required);
  r.found_by = "the largest demand of the cases that capture (" +
               std::to_string(req->observations()) + " observed), set by " + req->set_by() +
               FormatNumbers("; with the %g %% margin: value / (1 − %g)", 100 * in.margin_required,
                             in.margin_required);
  return r;
}

void VerifyWheelRows(const RemedyInputs& in, Remedy* momentum, Remedy* torque) {
  std::vector<std::string> texts;
  std::optional<bool> verified;
  auto add = [&](const std::optional<WheelVerification>& v, const std::string& label) {
    if (!v) return;
    texts.push_back(CheckText(*v, label));
    verified = verified.value_or(true) && v->verified;
  };
  add(in.exact_wheel_momentum_case, in.wheel->set_by);
  add(in.exact_wheel_torque_case, in.wheel->torque_set_by);
  std::string text;
  for (const std::string& t : texts) text += (text.empty() ? "" : "; ") + t;
  if (text.empty()) text = "not re-simulated: no case captured";
  for (Remedy* r : {momentum, torque}) {
    r->addresses = {"wheel_momentum", "wheel_torque"};  // one wheel: both limits change together
    r->verified = verified;
    r->verification = text;
  }
}

/// min ω_crit over the boundary points within the study's misalignment.
Remedy SpinRow(const RemedyInputs& in) {
  Remedy r;
  r.remedy = "debris_spin_max";
  r.unit = "deg/s";
  r.restriction = true;
  r.description =
      "at the study's wheel, the largest debris spin that stays below the saturation boundary "
      "for every misalignment up to the study's largest (conservative: the smallest critical "
      "spin of those boundary points)";
  r.current = in.spin_max_deg_s.value;
  r.addresses = {"wheel_momentum"};
  if (in.boundary == nullptr) {
    r.reason = in.boundary_missing;
    r.found_by = r.reason;
    r.verification = "nothing to check (no value)";
    return r;
  }
  const BoundarySummary& b = *in.boundary;
  const std::optional<double> m_max = in.misalignment_max_mm.value;
  const BoundaryPointSummary* lowest = nullptr;
  long within = 0, without_spin = 0;
  for (const BoundaryPointSummary& p : b.points) {
    if (b.misalignment_is_coordinate && m_max && p.misalignment_mm && *p.misalignment_mm > *m_max) {
      continue;
    }
    ++within;
    if (!p.critical_spin_deg_s) {
      ++without_spin;
      continue;
    }
    if (lowest == nullptr || *p.critical_spin_deg_s < *lowest->critical_spin_deg_s) lowest = &p;
  }
  const std::string scope =
      !b.misalignment_is_coordinate ? "every boundary point (misalignment_mm is not a coordinate)"
      : m_max ? FormatNumbers("the boundary points with misalignment_mm ≤ %g", *m_max)
              : "every boundary point (the study gives no largest misalignment)";
  if (lowest == nullptr) {
    r.reason = "no critical spin among " + scope + " (" + std::to_string(within) + " points)";
    r.found_by = r.reason;
    r.verification = "nothing to check (no value)";
    return r;
  }
  r.value = lowest->critical_spin_deg_s;
  r.found_by = "smallest critical spin over " + scope + " (" + std::to_string(within) +
               " points), set by " + lowest->label + " [" + lowest->status + "]" +
               FormatNumbers(" at H_max = %g N·m·s", b.wheel_momentum_max);
  if (lowest->status == "below_range") r.found_by += "; ω_crit is at most this (censored)";
  if (without_spin > 0) {
    r.found_by += "; " + std::to_string(without_spin) +
                  " of them have no critical spin (left out: the value may be lower)";
  }
  r.verified = lowest->verified;
  r.verification = lowest->label + ": " + lowest->verification;
  if (!b.fit_verification.empty()) r.verification += "; " + b.fit_verification;
  return r;
}

/// The largest m with ω_crit ≥ the study's largest spin at every point with misalignment ≤ m.
Remedy MisalignmentRow(const RemedyInputs& in) {
  Remedy r;
  r.remedy = "misalignment_max";
  r.unit = "mm";
  r.restriction = true;
  r.description =
      "at the study's wheel, the largest misalignment tolerance for which every boundary point "
      "up to it has a critical spin at least the study's largest spin";
  r.current = in.misalignment_max_mm.value;
  r.addresses = {"wheel_momentum"};
  auto none = [&r](const std::string& why) {
    r.reason = why;
    r.found_by = why;
    r.verification = "nothing to check (no value)";
    return r;
  };
  if (in.boundary == nullptr) return none(in.boundary_missing);
  const BoundarySummary& b = *in.boundary;
  if (!b.misalignment_is_coordinate)
    return none("misalignment_mm is not a coordinate of the boundary");
  const std::optional<double> w_max = in.spin_max_deg_s.value;
  if (!w_max) return none("the study gives no largest spin (" + in.spin_max_deg_s.from + ")");
  // A point passes when its ω_crit is known to be ≥ the largest spin: a root or a lower bound
  // (above_range) at least w_max; an upper bound (below_range) or no value does not certify it.
  auto passes = [&](const BoundaryPointSummary& p) {
    return p.critical_spin_deg_s && p.status != "below_range" && *p.critical_spin_deg_s >= *w_max;
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double first_fail = kInf;
  const BoundaryPointSummary* failing = nullptr;
  for (const BoundaryPointSummary& p : b.points) {
    if (p.misalignment_mm && !passes(p) && *p.misalignment_mm < first_fail) {
      first_fail = *p.misalignment_mm;
      failing = &p;
    }
  }
  std::optional<double> m_star;
  for (const BoundaryPointSummary& p : b.points) {
    if (p.misalignment_mm && *p.misalignment_mm < first_fail) {
      m_star = std::max(m_star.value_or(-kInf), *p.misalignment_mm);
    }
  }
  if (!m_star) {
    return none(
        failing == nullptr
            ? std::string("the boundary has no points")
            : FormatNumbers("even the boundary's smallest misalignment (%g mm) ", first_fail) +
                  (failing->critical_spin_deg_s
                       ? FormatNumbers("has ω_crit = %g deg/s < the largest spin %g deg/s",
                                       *failing->critical_spin_deg_s, *w_max)
                       : std::string("has no critical spin")) +
                  " (" + failing->label + "); the boundary does not cover smaller ones");
  }
  r.value = m_star;
  r.found_by = FormatNumbers("every boundary point with misalignment_mm ≤ %g has ω_crit ≥ %g deg/s",
                             *m_star, *w_max);
  r.found_by += failing != nullptr
                    ? " (the largest spin, " + in.spin_max_deg_s.from + "); the next, " +
                          failing->label + ", does not: the tolerance lies between the two"
                    : " (the largest spin, " + in.spin_max_deg_s.from +
                          "); every point passes, so the tolerance is at least the boundary's "
                          "largest misalignment";
  long checked = 0, passed = 0, points = 0;
  for (const BoundaryPointSummary& p : b.points) {
    if (!p.misalignment_mm || *p.misalignment_mm > *m_star) continue;
    ++points;
    if (p.verified) ++checked;
    if (p.verified == true) ++passed;
  }
  if (passed < checked)
    r.verified = false;
  else if (checked == points)
    r.verified = true;
  r.verification =
      std::to_string(passed) + " of " + std::to_string(points) +
      " boundary points up to it checked independently without a counterexample" +
      (checked < points ? " (" + std::to_string(points - checked) + " not checked)" : "");
  if (!b.fit_verification.empty()) r.verification += "; " + b.fit_verification;
  return r;
}

std::string Number(double x) { return FormatNumbers("%.3g", x); }

/// The remedy in a few words, for the verdict sentence.
std::string Describe(const Remedies& all, const Remedy& r) {
  const auto now = [](const Remedy& x) {
    return x.current ? Number(*x.current) : std::string("—");
  };
  if (r.remedy == "wheel_momentum" || r.remedy == "wheel_torque") {
    // One wheel; a limit that already suffices is kept, not shrunk.
    std::string wheel, was;
    for (const Remedy* x : {&all.rows[0], &all.rows[1]}) {
      const std::optional<double> change = x->RelativeChange();
      if (!change || *change <= 0) continue;
      wheel += (wheel.empty() ? "" : ", ") + Number(*x->value_with_margin) + " " + x->unit;
      was += (was.empty() ? "" : ", ") + now(*x);
    }
    return "a " + wheel + " wheel (now " + was + ")";
  }
  if (r.remedy == "debris_spin_max")
    return "debris spin at most " + Number(*r.value) + " deg/s (now " + now(r) + ")";
  if (r.remedy == "misalignment_max")
    return "misalignment at most " + Number(*r.value) + " mm (now " + now(r) + ")";
  if (r.remedy == "thrust_per_axis") {
    return "thrust " + Number(*r.value_with_margin) + " N per axis (now " + now(r) + ")" +
           (r.verified ? "" : ", not re-simulated");
  }
  return "a delta-v budget of " + Number(*r.value_with_margin) + " m/s (now " + now(r) + ")";
}

void ChooseCheapest(const RemedyInputs& in, Remedies* out) {
  std::vector<std::optional<double>> cost(out->rows.size());
  for (std::size_t i = 0; i < out->rows.size(); ++i) cost[i] = out->rows[i].RelativeChange();
  // The wheel is one remedy: its change is the larger of its two rows'.
  if (cost[0] && cost[1]) cost[0] = cost[1] = std::max(*cost[0], *cost[1]);
  for (std::size_t i = 0; i < out->rows.size(); ++i) {
    const Remedy& r = out->rows[i];
    if (r.feasible_after != true || r.verified == false || !cost[i] || *cost[i] <= 0) continue;
    if (!out->cheapest || *cost[i] < *cost[*out->cheapest]) out->cheapest = i;
  }
  if (out->cheapest) {
    out->cheapest_text = Describe(*out, out->rows[*out->cheapest]);
    return;
  }
  if (Assess(in.table->rows, in.margin_required).verdict == Verdict::kFeasible) {
    out->cheapest_text = "none needed (feasible)";
  } else if (in.table->not_captured.count > 0) {
    out->cheapest_text = "none found (" + std::to_string(in.table->not_captured.count) +
                         " cases do not capture even with the limits lifted)";
  } else {
    std::string needed;
    for (std::size_t i = 0; i < out->rows.size(); ++i) {
      if (cost[i] && *cost[i] > 0 && !out->rows[i].restriction) {
        needed += (needed.empty() ? "" : ", ") + out->rows[i].remedy;
      }
    }
    out->cheapest_text = "no single remedy makes it feasible" +
                         (needed.empty() ? std::string("") : " (needed together: " + needed + ")");
  }
}

}  // namespace

std::string CheapestRule() {
  return "the row with the smallest relative change from the current design among those with "
         "feasible_after true, verified not false and relative_change > 0; the wheel's two rows "
         "are one remedy whose change is the larger of theirs. relative_change: capacity rows "
         "(value_with_margin − current)/current, restriction rows (current − value)/current";
}

std::optional<double> Remedy::RelativeChange() const {
  const std::optional<double> v = restriction ? value : value_with_margin;
  if (!v || !current || *current <= 0) return std::nullopt;
  return restriction ? (*current - *v) / *current : (*v - *current) / *current;
}

json Remedy::ToJson() const {
  json j{{"remedy", remedy},
         {"description", description},
         {"value", analysis::ValueOrNull(value)},
         {"value_with_margin", analysis::ValueOrNull(value_with_margin)},
         {"unit", unit},
         {"current", analysis::ValueOrNull(current)},
         {"relative_change", analysis::ValueOrNull(RelativeChange())},
         {"found_by", found_by},
         {"verified", analysis::ValueOrNull(verified)},
         {"verification", verification},
         {"feasible_after", analysis::ValueOrNull(feasible_after)},
         {"addresses", addresses}};
  if (!reason.empty()) j["reason"] = reason;
  return j;
}

json Remedies::ToJson() const {
  json list = json::array();
  for (const Remedy& r : rows) list.push_back(r.ToJson());
  return json{{"rows", list},
              {"cheapest", cheapest ? json(rows[*cheapest].remedy) : json(nullptr)},
              {"cheapest_text", cheapest_text},
              {"cheapest_rule", CheapestRule()}};
}

Remedies FindRemedies(const RemedyInputs& in) {
  Remedies out;
  const Capacities& c = in.current;
  Remedy h = CapacityRow(in, "wheel_momentum", "N·m·s",
                         "the smallest wheel momentum capacity H_max (the envelope's measure) with "
                         "which every capturing case fits",
                         c.wheel_momentum);
  Remedy t = CapacityRow(in, "wheel_torque", "N·m",
                         "the smallest per-wheel torque limit with which every capturing case fits",
                         c.wheel_torque);
  VerifyWheelRows(in, &h, &t);
  Remedy f = CapacityRow(in, "thrust_per_axis", "N",
                         "the thrust per axis every capturing case needs", c.thrust_per_axis);
  const std::string thrust_case =
      f.value ? Row(*in.table, "thrust_per_axis")->set_by() : std::string("no case");
  f.verification =
      in.thrust_lifted
          ? "not re-simulated: the measured peak of " + thrust_case +
                " with the thrust limit lifted; a run with the limit at or above it is the same run"
          : "not re-simulated: the controller scales its command into the thrust limit, so the "
            "peak of " +
                thrust_case + " is at most the current limit";
  Remedy dv =
      CapacityRow(in, "delta_v", "m/s", "the delta-v every capturing case needs", c.delta_v);
  dv.verification =
      "not re-simulated: delta-v is a budget, not a limit of the run (the measured "
      "delta-v of the case that sets it)";
  // A controller that scales into the thrust limit and reaches it hides its demand: the peak is
  // the limit, the demand at least that. No thrust can be named from it.
  const bool thrust_unknown = !in.thrust_lifted && f.value && f.current && *f.value >= *f.current;
  if (thrust_unknown) {
    f.verification += "; it reached the limit, so the demand is unknown (at least the limit): "
                      "no thrust is named from it";
  }
  out.rows = {h, t, SpinRow(in), MisalignmentRow(in), f, dv};
  for (Remedy& r : out.rows) SetFeasibleAfter(in, &r);
  if (thrust_unknown) out.rows[4].feasible_after.reset();
  ChooseCheapest(in, &out);
  return out;
}

}  // namespace tumbledock::feasibility
