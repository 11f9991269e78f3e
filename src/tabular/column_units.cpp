#include "tabular/column_units.h"

#include <array>
#include <map>
#include <utility>

namespace tumbledock::tabular {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string UnitOf(const std::string& column_name) {
  std::string leaf = column_name.substr(0, column_name.find('['));
  const std::size_t dot = leaf.rfind('.');
  if (dot != std::string::npos) leaf = leaf.substr(dot + 1);
  // Metrics whose names carry no suffix: the unit they are written in.
  static const std::map<std::string, std::string> kNamed{
      {"peak_wheel_momentum", "N·m·s"},   {"peak_wheel_momentum_per_wheel", "N·m·s"},
      {"wheel_momentum_limit", "N·m·s"},  {"peak_demanded_wheel_momentum", "N·m·s"},
      {"peak_wheel_torque", "N·m"},       {"peak_demanded_wheel_torque", "N·m"},
      {"peak_thrust", "N"},               {"peak_demanded_thrust", "N"},
      {"delta_v", "m/s"},                 {"capture_time", "s"},
      {"saturation_time", "s"},           {"end_time", "s"},
  };
  if (const auto it = kNamed.find(leaf); it != kNamed.end()) return it->second;
  // Longest suffixes first: "_deg_s" before "_s", "_Nms" before "_N".
  static const std::array<std::pair<const char*, const char*>, 11> kSuffixes{{
      {"_deg_s", "deg/s"}, {"_m_s", "m/s"}, {"_kg_m2", "kg·m²"}, {"_Nms", "N·m·s"},
      {"_Nm", "N·m"},      {"_N", "N"},     {"_deg", "deg"},     {"_mm", "mm"},
      {"_hz", "Hz"},       {"_s", "s"},     {"_m", "m"},
  }};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (EndsWith(leaf, suffix)) return unit;
  }
  return "-";
}

}  // namespace tumbledock::tabular
