// report.html: the feasibility report's answer — the verdict sentence (the page's first line),
// the probability of success and the remedies table ("what would make it feasible").
#include "report/html_report.h"
#include "report/html_report_internal.h"

namespace tumbledock::report::internal {

using nlohmann::json;

std::string VerdictSentence(const json& result) {
  if (!result.contains("verdict_sentence") || !result["verdict_sentence"].is_string()) return "";
  return "<p class=\"headline\" id=\"verdict-sentence\">" + Esc(result["verdict_sentence"]) +
         "</p>\n";
}

std::string SuccessProbability(const json& result) {
  if (!result.contains("probability_of_success") || !result["probability_of_success"].is_object()) {
    return "";
  }
  const json& p = result["probability_of_success"];
  std::string html = "<h2>Probability of success</h2>\n";
  if (p["estimate"].is_null()) {
    return html + "<p class=\"bad\" id=\"probability\">Not estimated: " +
           Esc(p.value("reason", json(""))) + "</p>\n";
  }
  html += "<p id=\"probability\"><b>P(success) = " + Esc(p["estimate"]) + "</b>, 95 % interval [" +
          Esc(p["lower_95"]) + ", " + Esc(p["upper_95"]) + "] (" + Esc(p["successes"]) + " of " +
          Esc(p["cases"]) +
          " Monte Carlo cases, Clopper–Pearson): " + Esc(p.value("definition", json(""))) +
          ".</p>\n";
  const json& causes = p.value("failures_by_cause", json::object());
  if (!causes.empty()) {
    html += "<table><tr><th>failure cause</th><th>cases</th></tr>\n";
    for (auto it = causes.begin(); it != causes.end(); ++it) {
      html += "<tr><td>" + HtmlEscape(it.key()) + "</td><td class=\"num\">" + Esc(it.value()) +
              "</td></tr>\n";
    }
    html += "</table>\n<p>A case counts under each cause it has.</p>\n";
  }
  return html;
}

std::string RemediesTable(const json& result) {
  if (!result.contains("remedies") || !result["remedies"].is_object()) return "";
  const json& r = result["remedies"];
  const std::string cheapest = r.value("cheapest", json()).is_string() ? Text(r["cheapest"]) : "";
  std::string html =
      "<h2>What would make it feasible</h2>\n<p>Cheapest remedy: <b>" +
      Esc(r.value("cheapest_text", json(""))) +
      "</b></p>\n<table id=\"remedies\"><tr><th>remedy</th><th>value</th><th>with margin</th>"
      "<th>now</th><th>unit</th><th>change</th><th>verified</th><th>feasible after</th>"
      "<th>found by / verification</th></tr>\n";
  for (const json& row : r.value("rows", json::array())) {
    const std::string name = Text(row.value("remedy", json("")));
    const json verified = row.value("verified", json());
    const json after = row.value("feasible_after", json());
    const std::string css = name == cheapest                       ? "good"
                            : row.value("value", json()).is_null() ? "warn"
                            : verified == json(false)              ? "bad"
                                                                   : "";
    html += "<tr class=\"" + css + "\"><td>" + HtmlEscape(name) + "<br><small>" +
            Esc(row.value("description", json(""))) + "</small></td><td class=\"num\">" +
            Esc(row.value("value", json())) + "</td><td class=\"num\">" +
            Esc(row.value("value_with_margin", json())) + "</td><td class=\"num\">" +
            Esc(row.value("current", json())) + "</td><td>" + Esc(row.value("unit", json(""))) +
            "</td><td class=\"num\">" + Esc(row.value("relative_change", json())) + "</td><td>" +
            Esc(verified) + "</td><td>" + Esc(after) + "</td><td>" +
            Esc(row.value("found_by", json(""))) + "<br><small>" +
            Esc(row.value("verification", json(""))) + "</small></td></tr>\n";
  }
  html += "</table>\n<p>Cheapest: " + Esc(r.value("cheapest_rule", json(""))) + ".</p>\n";
  return html;
}

}  // namespace tumbledock::report::internal
