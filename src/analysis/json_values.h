#pragma once
/// JSON of numbers that may be missing, as the campaign journal (cases.jsonl) and report.json
/// write them: a non-finite number or an empty optional is null (JSON has no NaN or infinity,
/// and nlohmann::json would write NaN as null anyway, silently).
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

namespace tumbledock::analysis {

/// x, or null when x is NaN or infinite.
inline nlohmann::json NumberOrNull(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

/// *value, or null when there is none.
template <typename T>
nlohmann::json ValueOrNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace tumbledock::analysis
