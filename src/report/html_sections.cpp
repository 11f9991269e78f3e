// report.html: the sections of the page that read the result's own fields — the verdict, the
// requirement table, the wheel recommendation, a part's quality badge — and the fixed ones: the
// assumptions and known model limits, the provenance.
#include "report/html_report.h"
#include "report/html_report_internal.h"

namespace tumbledock::report::internal {

using nlohmann::json;

std::string VerdictSection(const json& result) {
  if (!result.contains("verdict")) return "";
  const std::string verdict = Text(result["verdict"]);
  const std::string css =
      verdict == "feasible" ? "feasible" : verdict == "marginal" ? "marginal" : "infeasible";
  std::string html = "<div class=\"verdict " + css + "\" id=\"verdict\">Verdict: " +
                     HtmlEscape(verdict);
  const bool low = result.value("confidence", std::string("")) == "low";
  if (low) html += " <span class=\"confidence\" id=\"confidence\">(low confidence)</span>";
  if (result.contains("verdict_reason")) html += "<small>" + Esc(result["verdict_reason"]) + "</small>";
  if (low && result.contains("confidence_reason")) {
    html += "<small>Low confidence: " + Esc(result["confidence_reason"]) + "</small>";
  }
  html += "</div>\n";
  if (result.contains("verdict_rules")) html += "<p>" + Esc(result["verdict_rules"]) + "</p>\n";
  if (result.contains("quality_rules")) html += "<p>Quality: " + Esc(result["quality_rules"]) + "</p>\n";
  return html;
}

/// The study's wheel (feasibility: from all captured demands, verified by re-simulation).
std::string WheelRecommendation(const json& result) {
  if (!result.contains("wheel_recommendation") || !result["wheel_recommendation"].is_object()) {
    return "";
  }
  const json& w = result["wheel_recommendation"];
  std::string html = "<h2>Wheel recommendation</h2>\n<p>" + Esc(w.value("definition", json(""))) +
                     "</p>\n" + NumbersTable(w);
  return html;
}

std::string DiagnosisLine(const json& result) {
  std::string text;
  if (result.contains("diagnosis") && result["diagnosis"].is_object()) {
    const json& d = result["diagnosis"];
    if (d.value("reason", std::string("none")) != "none") text = d.value("message", std::string(""));
  } else if (result.contains("summary") && result["summary"].is_object()) {
    text = result["summary"].value("reason_text", std::string(""));
  } else if (result.contains("not_captured") && result["not_captured"].is_object()) {
    text = result["not_captured"].value("diagnosis_text", std::string(""));
  }
  if (text.empty()) return "";
  return "<p class=\"bad\" id=\"diagnosis\">Why not captured: " + HtmlEscape(text) + "</p>\n";
}

std::string QualityBadge(const json& part) {
  if (!part.contains("quality") || !part["quality"].is_object()) return "";
  const json& q = part["quality"];
  const bool ok = q.value("status", std::string("")) == "ok";
  std::string reasons;
  for (const json& r : q.value("reasons", json::array())) reasons += (reasons.empty() ? "" : "; ") + Text(r);
  return "<p class=\"" + std::string(ok ? "good" : "bad") + "\">Quality: " +
         (ok ? std::string("ok") : "low — " + HtmlEscape(reasons)) + "</p>\n";
}

std::string RequirementTable(const json& result) {
  if (!result.contains("requirements") || !result["requirements"].is_array()) return "";
  std::string html =
      "<h2>Requirements</h2>\n<table><tr><th>requirement</th><th>required (largest captured demand)</th>"
      "<th>available</th><th>unit</th><th>margin</th><th>status</th><th>set by</th></tr>\n";
  for (const json& r : result["requirements"]) {
    const std::string status = r.value("status", "");
    const std::string css = status == "met" ? "good" : status == "marginal" ? "warn"
                            : status == "not_met" ? "bad" : "";
    html += "<tr class=\"" + css + "\"><td>" + Esc(r.value("name", json(""))) + "<br><small>" +
            Esc(r.value("description", json(""))) + "</small></td><td class=\"num\">" +
            Esc(r.value("required", json())) + "</td><td class=\"num\">" +
            Esc(r.value("available", json())) + "</td><td>" + Esc(r.value("unit", json(""))) +
            "</td><td class=\"num\">" + Esc(r.value("margin", json())) + "</td><td>" +
            Esc(status) + "</td><td>" + Esc(r.value("set_by", json(""))) +
            (r.contains("summary") ? "<br><small>" + Esc(r["summary"]) + "</small>" : "") +
            "</td></tr>\n";
  }
  html += "</table>\n";
  if (result.contains("margin_definition")) {
    html += "<p>Margin: " + Esc(result["margin_definition"]) + "</p>\n";
  }
  return html;
}

namespace {

// The model's assumptions and limits a reader must keep in mind (docs/model.md, docs/sdre.md,
// reports/README.md).
constexpr const char kAssumptions[] = R"html(
<h2>Assumptions and known model limits</h2>
<ul>
<li>Rigid bodies; the debris is torque-free and its motion is known exactly to the controller
(no estimation, no sensor noise, no delays beyond the zero-order hold at the control rate).</li>
<li>Exact two-body relative motion in the debris' LVLH frame; no drag, J2 or solar pressure.</li>
<li>The SDRE controller has no integral action: a disturbance it does not model (a wrong
assumed misalignment) leaves a standing error instead of being integrated away.</li>
<li>Holding an off-centre grip point on a spinning debris takes continuous thrust; a thruster
misaligned by d_C adds the torque d_C × F_C, which the wheels absorb secularly during the whole
approach. This load is absent from the paper's figures and is why our wheel momentum exceeds
the paper's 1 N·m·s (reports/README.md).</li>
<li>A chaser starting at rest with empty wheels that ends up turning with the debris holds
|h_w| ≈ |I_C·w_DI|: no weight R can push the feasible spin of a spherical debris past H_max/I_C.</li>
<li>Peaks, Δv and saturation cover the approach up to the capture time, the start of the dwell
that confirms capture (src/sim/simulation.h); the dwell and any post-capture holding are not
included.</li>
<li>Paper slips not reproduced (docs/model.md): the stabilising CARE solution uses n (not 2n)
stable eigenvalues; eq. 29's circular-orbit terms are replaced by the exact dynamics; the
cylinder with h = r has I_xx = I_yy = (2/3)·I_zz, not 4·I_zz; "Attitude 750 km" is the altitude.</li>
<li>Numbers are from finite samples and local searches: a Monte Carlo or worst-case search
finds a lower bound on the true worst case, not a guarantee.</li>
</ul>
)html";

}  // namespace

std::string AssumptionsSection() { return kAssumptions; }

std::string ProvenanceSection(const json& report) {
  std::string html = "<h2>Provenance</h2>\n<table>";
  const json& p = report["provenance"];
  for (auto it = p.begin(); it != p.end(); ++it) {
    html += "<tr><th>" + HtmlEscape(it.key()) + "</th><td>" + Esc(it.value()) + "</td></tr>";
  }
  html += "</table>\n<p>Rerun: <code>tumbledock run " +
          HtmlEscape(p.value("study_file", std::string("STUDY.json"))) +
          "</code> at commit <code>" + HtmlEscape(p.value("git_commit", std::string("?"))) +
          "</code> (same study and seed give the same numbers for any thread count).</p>\n"
          "<details><summary>The resolved study (every default filled in)</summary><pre>" +
          HtmlEscape(report["study"].dump(2)) + "</pre></details>\n";
  return html;
}

}  // namespace tumbledock::report::internal
