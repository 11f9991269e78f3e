#pragma once
/// Reading JSON input strictly: a clear error (file, line:column or JSON pointer) for a missing
/// file, an empty file, broken JSON, NaN/Infinity as text, out-of-range numbers and duplicate
/// keys (which nlohmann::json would otherwise resolve silently, last one winning).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace tumbledock::schema {

/// Parses `text` (named `file` in messages). Throws ConfigError; a NUL byte anywhere is refused
/// with its line and column (nlohmann's parser would stop at it and ignore the rest).
nlohmann::json ParseJsonStrict(const std::string& text, const std::string& file);

/// Reads and parses a regular file of at most `max_bytes` (core/input_limits.h). Throws
/// ConfigError for a missing or unreadable file, a FIFO, a device or anything else that is not a
/// regular file (refused before it is opened: a FIFO would block, /dev/zero never ends), and a
/// file above the limit (refused before it is read).
nlohmann::json ReadJsonFile(const std::string& path, std::uintmax_t max_bytes);

}  // namespace tumbledock::schema
