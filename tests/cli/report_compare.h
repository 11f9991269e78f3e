#pragma once
// Comparing two runs' reports: the same numbers, whatever their wall-clock times.
#include <nlohmann/json.hpp>
#include <string>

#include "run_tool.h"

namespace tumbledock::testing {

/// `j` without its wall-clock times (every key that holds one), recursively.
inline nlohmann::json WithoutTimes(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* key : {"wall_time_s", "cases_per_second", "evaluations_per_second"}) j.erase(key);
    for (auto& [key, value] : j.items()) value = WithoutTimes(value);
  } else if (j.is_array()) {
    for (nlohmann::json& value : j) value = WithoutTimes(value);
  }
  return j;
}

/// report.json's result of a run folder, without its wall-clock times.
inline nlohmann::json ResultWithoutTimes(const std::string& dir) {
  return WithoutTimes(nlohmann::json::parse(ReadText(dir + "/report.json")).at("result"));
}

}  // namespace tumbledock::testing
