#pragma once
/// Reading JSON input strictly: a clear error (file, line:column or JSON pointer) for a missing
/// file, an empty file, broken JSON, NaN/Infinity as text, out-of-range numbers and duplicate
/// keys (which nlohmann::json would otherwise resolve silently, last one winning).
#include <nlohmann/json.hpp>
#include <string>

namespace tumbledock::schema {

/// Parses `text` (named `file` in messages). Throws ConfigError.
nlohmann::json ParseJsonStrict(const std::string& text, const std::string& file);

/// Reads and parses a file. Throws ConfigError (missing or unreadable file included).
nlohmann::json ReadJsonFile(const std::string& path);

}  // namespace tumbledock::schema
