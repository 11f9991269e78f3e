#include "report/html_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "schema/json_io.h"
#include "schema/schema_validation.h"

namespace tumbledock::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Readable on screen and in print; no external fonts.
constexpr const char kCss[] = R"css(
body{font-family:"DejaVu Sans",Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;
color:#222;line-height:1.4}
h1{margin-bottom:.2em}h2{border-bottom:2px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
.subtitle{color:#555;margin-top:0}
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

std::string Text(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return "—";
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number_float()) {
    const double v = value.get<double>();
    std::ostringstream s;
    // Six significant digits: enough to compare with the paper, short enough to read.
    s << std::setprecision(6) << v;
    return s.str();
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + Text(value[i]);
    return out + "]";
  }
  return value.dump();
}

std::string Esc(const json& value) { return HtmlEscape(Text(value)); }

/// The unit of a quantity from its key (units are part of every key, README) or `units`.
std::string UnitOf(const std::string& key, const json& units) {
  if (units.is_object() && units.contains(key) && units[key].is_string()) {
    return units[key].get<std::string>();
  }
  struct Suffix {
    const char* suffix;
    const char* unit;
  };
  // Longest suffixes first so that _m_s is not read as _s.
  static const Suffix kSuffixes[] = {
      {"_deg_s", "deg/s"}, {"_m_s", "m/s"}, {"_Nms", "N·m·s"}, {"_Nm", "N·m"}, {"_kg_m2", "kg·m²"},
      {"_deg", "deg"},     {"_mm", "mm"},   {"_kg", "kg"},     {"_N", "N"},    {"_s", "s"},
      {"_m", "m"},         {"_hz", "Hz"}};
  for (const Suffix& s : kSuffixes) {
    const std::string suffix = s.suffix;
    if (key.size() > suffix.size() &&
        key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return s.unit;
    }
  }
  // MODEL.md's metric names, whose unit is fixed by MODEL.md.
  if (key.rfind("peak_wheel_momentum", 0) == 0 || key.rfind("final_wheel_momentum", 0) == 0 ||
      key == "wheel_momentum_limit") {
    return "N·m·s";
  }
  if (key == "delta_v") return "m/s";
  if (key == "peak_wheel_torque") return "N·m";
  if (key == "peak_thrust") return "N";
  return "";
}

/// Rows "a / b / c | value | unit" for the scalars (and short vectors) of an object.
void FlattenRows(const json& object, const std::string& prefix, const json& units,
                 const std::string& inherited_unit, int depth, std::vector<std::string>* rows) {
  constexpr std::size_t kMaxRows = 120;  // a table longer than this is no longer read
  for (auto it = object.begin(); it != object.end() && rows->size() < kMaxRows; ++it) {
    const std::string& key = it.key();
    if (key == "files" || key == "units" || key == "line" || key == "sweep_curve") continue;
    const std::string label = prefix.empty() ? key : prefix + " / " + key;
    const json& v = it.value();
    const bool short_vector =
        v.is_array() && v.size() <= 4 &&
        std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_number(); });
    // A child without a unit of its own takes its parent's (quantiles of a peak); correlations
    // and counts are dimensionless whatever their keys say.
    const bool dimensionless = key.rfind("correlation", 0) == 0 || key == "status_counts";
    const std::string own = UnitOf(key, units);
    const std::string unit = dimensionless ? "-" : !inherited_unit.empty() ? inherited_unit : own;
    if (v.is_object()) {
      if (depth < 4) {
        FlattenRows(v, label, v.contains("units") ? v["units"] : units,
                    dimensionless ? "-" : (own.empty() ? inherited_unit : own), depth + 1, rows);
      }
    } else if (v.is_primitive() || short_vector) {
      if (v.is_string() && v.get<std::string>().empty()) continue;
      const std::string css = v.is_number() ? " class=\"num\"" : "";
      rows->push_back("<tr><td>" + HtmlEscape(label) + "</td><td" + css + ">" + Esc(v) +
                      "</td><td>" + HtmlEscape(v.is_number() || short_vector ? unit : "") +
                      "</td></tr>");
    }
  }
}

std::string NumbersTable(const json& object) {
  std::vector<std::string> rows;
  FlattenRows(object, "", object.contains("units") ? object["units"] : json(), "", 0, &rows);
  if (rows.empty()) return "";
  std::string html = "<table><tr><th>quantity</th><th>value</th><th>unit</th></tr>";
  for (const std::string& r : rows) html += r;
  return html + "</table>\n";
}

/// What a figure shows, from its file stem (report/gnuplot.cpp, report/campaign_output.cpp).
std::string Caption(const std::string& stem) {
  static const std::vector<std::pair<std::string, std::string>> kCaptions = {
      {"trajectory_3d", "Relative trajectory in the debris' LVLH frame O [m]: chaser centre of mass "
                        "r_CD and the docking-point offset r_pts (cf. paper Fig. 2)."},
      {"quaternion", "Relative attitude q_CD, vector part [-] (cf. paper Fig. 3)."},
      {"relative_rate", "Relative angular velocity w_CD in D [deg/s] (cf. paper Fig. 4)."},
      {"wheel_momentum", "Reaction-wheel momentum h_w in C and its norm [N·m·s], with H_max when "
                         "the study limits it (cf. paper Fig. 5)."},
      {"wheel_torque", "Wheel torque command τ_w in C [N·m]."},
      {"thrust", "Thrust F in C [N] (cf. paper Fig. 6)."},
      {"docking_position", "Docking-point offset r_pts in O [m] (cf. paper Fig. 7)."},
      {"docking_velocity", "Docking-point relative velocity v_pts in O [m/s] (cf. paper Fig. 8)."},
      {"peak_wheel_momentum_cases", "Peak wheel momentum |h_w| of each case [N·m·s] against the "
                                    "case's H_max (cf. paper Figs. 10, 11, 15, 16)."},
      {"feasible_plane", "Feasible (captured, not saturated) and infeasible cases in the plane "
                         "of the first two varied parameters."},
      {"sweep", "Peak wheel momentum along the sweep [N·m·s] (cf. paper Fig. 17)."},
  };
  for (const auto& [name, caption] : kCaptions) {
    if (stem == name) return caption;
  }
  if (stem.rfind("peak_vs_", 0) == 0) {
    return "Peak wheel momentum [N·m·s] of each case against " + stem.substr(8) + ".";
  }
  std::string words = stem;
  for (char& c : words) if (c == '_') c = ' ';
  return words + ".";
}

bool IsPng(const std::string& bytes) {
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

/// The figures named in `files` (values ending in .png), embedded.
std::string Figures(const json& files, const std::string& directory, const std::string& sub,
                    const std::string& title) {
  if (!files.is_object()) return "";
  std::string html;
  for (auto it = files.begin(); it != files.end(); ++it) {
    if (!it.value().is_string()) continue;
    const std::string name = it.value().get<std::string>();
    if (fs::path(name).extension() != ".png") continue;
    const fs::path path = fs::path(directory) / sub / name;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string stem = fs::path(name).stem().string();
    const std::string shown = (fs::path(sub) / name).string();
    if (!in || !IsPng(bytes.str())) {
      html += "<p class=\"missing\">figure " + HtmlEscape(shown) + " is missing or not a PNG</p>\n";
      continue;
    }
    html += "<figure><img alt=\"" + HtmlEscape(title + ": " + stem) +
            "\" src=\"data:image/png;base64," + Base64(bytes.str()) + "\"><figcaption>" +
            HtmlEscape(shown + " — " + Caption(stem)) + "</figcaption></figure>\n";
  }
  return html;
}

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

/// A part's quality gate beside its heading.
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

}  // namespace

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += kAlphabet[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string RenderHtmlReport(const json& report, const std::string& directory) {
  const json& study = report["study"];
  const json& result = report["result"];
  const std::string kind = Text(report["kind"]);
  const std::string name = study.is_object() ? study.value("name", std::string("study")) : "study";
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      HtmlEscape(name + " — tumbledock " + kind + " report") + "</title>\n<style>" + kCss +
      "</style>\n</head>\n<body>\n<h1>" + HtmlEscape(name) + "</h1>\n<p class=\"subtitle\">tumbledock " +
      HtmlEscape(kind) + " report</p>\n";
  if (study.is_object() && study.contains("description") &&
      !study["description"].get<std::string>().empty()) {
    html += "<p>" + Esc(study["description"]) + "</p>\n";
  }
  html += VerdictSection(result);
  html += RequirementTable(result);
  html += WheelRecommendation(result);

  // Key numbers: the parts of a composite report one by one, else the result itself.
  if (result.contains("parts") && result["parts"].is_object()) {
    // The order a reader follows (JSON objects are sorted): nominal first, sizing last.
    std::vector<std::string> order = {"nominal", "montecarlo", "worstcase", "boundary", "sizing"};
    for (auto it = result["parts"].begin(); it != result["parts"].end(); ++it) {
      if (std::find(order.begin(), order.end(), it.key()) == order.end()) order.push_back(it.key());
    }
    for (const std::string& name : order) {
      if (!result["parts"].contains(name)) continue;
      const json& part = result["parts"][name];
      html += "<h2>Part: " + HtmlEscape(name) + "</h2>\n" + QualityBadge(part);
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
  html += kAssumptions;
  html += ProvenanceSection(report);
  html += "</body>\n</html>\n";
  return html;
}

void WriteHtmlReport(const std::string& directory) {
  const std::string path = (fs::path(directory) / "report.json").string();
  if (!fs::is_regular_file(path)) {
    throw ConfigError(directory, "",
                      "not a run folder: " + path + " does not exist (run a study into it first)");
  }
  const json report = schema::ReadJsonFile(path);
  std::vector<ConfigIssue> issues = schema::ValidateWithSchema(report, schema::ReportSchema(), path);
  if (!issues.empty()) throw ConfigError(std::move(issues));
  WriteFileAtomically((fs::path(directory) / kHtmlReportFile).string(),
                      RenderHtmlReport(report, directory));
}

}  // namespace tumbledock::report
