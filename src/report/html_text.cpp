// report.html: the report's values as text — HTML escaping, numbers, units read from keys, the
// key-numbers tables.
#include <algorithm>
#include <iomanip>
#include <sstream>
#include <vector>

#include "report/html_report.h"
#include "report/html_report_internal.h"

namespace tumbledock::report {

using nlohmann::json;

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

namespace internal {
namespace {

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
      {"_deg_s", "deg/s"}, {"_rad_s", "rad/s"}, {"_m_s", "m/s"}, {"_Nms", "N·m·s"}, {"_Nm", "N·m"}, {"_kg_m2", "kg·m²"},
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
    // diagnosis: one readable line of its own (internal::DiagnosisLine), not a table's rows.
    if (key == "files" || key == "units" || key == "line" || key == "sweep_curve" ||
        key == "diagnosis") {
      continue;
    }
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

}  // namespace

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

std::string NumbersTable(const json& object) {
  std::vector<std::string> rows;
  FlattenRows(object, "", object.contains("units") ? object["units"] : json(), "", 0, &rows);
  if (rows.empty()) return "";
  std::string html = "<table><tr><th>quantity</th><th>value</th><th>unit</th></tr>";
  for (const std::string& r : rows) html += r;
  return html + "</table>\n";
}

}  // namespace internal
}  // namespace tumbledock::report
