// report.html: the page skeleton (head, inline CSS, the order of the sections, a composite
// report's parts) and writing it beside report.json. The sections, the figures and the text of
// values are beside it (html_report_internal.h).
#include "report/html_report.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "report/html_report_internal.h"
#include "schema/json_io.h"
#include "schema/schema_validation.h"

namespace tumbledock::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using internal::Esc;
using internal::Figures;
using internal::NumbersTable;

// Readable on screen and in print; no external fonts.
constexpr const char kCss[] = R"css(
body{font-family:"DejaVu Sans",Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;
color:#222;line-height:1.4}
h1{margin-bottom:.2em}h2{border-bottom:2px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
.subtitle{color:#555;margin-top:0}
.headline{font-size:1.15em;font-weight:bold;background:#f0f0f0;border-left:6px solid #555;
padding:.5em .8em;margin:0 0 .5em}
.verdict{font-size:1.6em;font-weight:bold;padding:.6em 1em;border-radius:6px;margin:1em 0}
.verdict small{display:block;font-size:.55em;font-weight:normal;margin-top:.3em}
.feasible{background:#d9f2d9;border:2px solid #1a9641}
.marginal{background:#fff3cd;border:2px solid #e0a800}
.infeasible{background:#f8d7da;border:2px solid #d7191c}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}
th,td{border:1px solid #bbb;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#eee}td.num{text-align:right;font-family:"DejaVu Sans Mono",monospace}
tr.bad td{background:#fbe3e4}tr.warn td{background:#fff6d5}tr.good td{background:#eef8ee}
p.bad{background:#fbe3e4;padding:.3em .6em}p.good{background:#eef8ee;padding:.3em .6em}.confidence{color:#b35806}
figure{margin:1em 0;page-break-inside:avoid}figure img{max-width:100%;border:1px solid #ddd}
figcaption{color:#444;font-size:.9em}
pre{background:#f6f6f6;padding:.6em;overflow-x:auto;font-size:.8em}
.missing{color:#b00}
)css";

}  // namespace

std::string RenderHtmlReport(const json& report, const std::string& directory) {
  const json& study = report["study"];
  const json& result = report["result"];
  const std::string kind = internal::Text(report["kind"]);
  const std::string name = study.is_object() ? study.value("name", std::string("study")) : "study";
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      HtmlEscape(name + " — tumbledock " + kind + " report") + "</title>\n<style>" + kCss +
      "</style>\n</head>\n<body>\n" + internal::VerdictSentence(result) + "<h1>" +
      HtmlEscape(name) + "</h1>\n<p class=\"subtitle\">tumbledock " + HtmlEscape(kind) +
      " report</p>\n";
  if (study.is_object() && study.contains("description") &&
      !study["description"].get<std::string>().empty()) {
    html += "<p>" + Esc(study["description"]) + "</p>\n";
  }
  html += internal::VerdictSection(result);
  html += internal::DiagnosisLine(result);
  html += internal::RequirementTable(result);
  html += internal::SuccessProbability(result);
  html += internal::RemediesTable(result);
  html += internal::WheelRecommendation(result);

  // Key numbers: the parts of a composite report one by one, else the result itself.
  if (result.contains("parts") && result["parts"].is_object()) {
    // The order a reader follows (JSON objects are sorted): nominal first, sizing last.
    std::vector<std::string> order = {"nominal", "montecarlo", "sensitivity", "worstcase",
                                      "boundary", "sizing"};
    for (auto it = result["parts"].begin(); it != result["parts"].end(); ++it) {
      if (std::find(order.begin(), order.end(), it.key()) == order.end()) order.push_back(it.key());
    }
    for (const std::string& name : order) {
      if (!result["parts"].contains(name)) continue;
      const json& part = result["parts"][name];
      html += "<h2>Part: " + HtmlEscape(name) + "</h2>\n" + internal::QualityBadge(part);
      if (part.contains("status") && part["status"] != "ran") {
        html += "<p><b>" + Esc(part["status"]) + "</b>: " + Esc(part.value("message", json(""))) + "</p>\n";
      }
      if (part.contains("description")) html += "<p>" + Esc(part["description"]) + "</p>\n";
      if (part.contains("summary")) html += NumbersTable(part["summary"]);
      const std::string sub = part.value("directory", std::string(""));
      html += Figures(part.value("files", json::object()), directory, sub, name);
    }
  } else {
    html += "<h2>Key numbers</h2>\n" + NumbersTable(result);
    html += "<h2>Figures</h2>\n" + Figures(result.value("files", json::object()), directory, "", name);
  }
  html += internal::AssumptionsSection();
  html += internal::ProvenanceSection(report);
  html += "</body>\n</html>\n";
  return html;
}

void WriteHtmlReport(const std::string& directory) {
  const std::string path = (fs::path(directory) / "report.json").string();
  if (!fs::is_regular_file(path)) {
    throw ConfigError(directory, "",
                      "not a run folder: " + path + " does not exist (run a study into it first)");
  }
  const json report = schema::ReadJsonFile(path, kMaxReportFileBytes);
  std::vector<ConfigIssue> issues = schema::ValidateWithSchema(report, schema::ReportSchema(), path);
  if (!issues.empty()) throw ConfigError(std::move(issues));
  WriteFileAtomically((fs::path(directory) / kHtmlReportFile).string(),
                      RenderHtmlReport(report, directory));
}

}  // namespace tumbledock::report
