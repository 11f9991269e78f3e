#pragma once
/// report.html: the human report of a run directory, built from DIR/report.json and the PNG
/// figures beside it (for a feasibility study also those of its parts' sub-folders).
///
/// Self-contained: figures are embedded as base64 `data:image/png` URIs, the CSS is inline and
/// nothing external is referenced (no scripts, fonts or links), so the file can be mailed or
/// archived alone. Every text taken from the report is HTML-escaped. Order: the verdict
/// (feasibility), the requirement table, key numbers with their units, the figures of each part
/// with captions, the assumptions and known model limits, and the provenance (study, seed, git
/// commit) that lets anyone rerun it.
#include <nlohmann/json.hpp>
#include <string>

namespace tumbledock::report {

/// `text` with &, <, >, " and ' replaced by entities.
std::string HtmlEscape(const std::string& text);

/// RFC 4648 base64 (with padding) of arbitrary bytes.
std::string Base64(const std::string& bytes);

/// The HTML of a report; `directory` is where the figures named in the report are read from.
/// A figure that cannot be read is listed as missing (text), never as a broken image.
std::string RenderHtmlReport(const nlohmann::json& report, const std::string& directory);

inline constexpr const char kHtmlReportFile[] = "report.html";

/// Reads DIR/report.json, checks it against schemas/report.schema.json and writes
/// DIR/report.html atomically. Throws ConfigError (exit 2) for a folder without report.json or
/// with one that does not parse or validate.
void WriteHtmlReport(const std::string& directory);

}  // namespace tumbledock::report
