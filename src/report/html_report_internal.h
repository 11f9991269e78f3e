#pragma once
/// Private to report.html (not installed): the pieces RenderHtmlReport (html_report.cpp, the
/// page skeleton) puts together.
///  * html_text.cpp — a report value as text, units from keys, the key-numbers table;
///  * html_sections.cpp — the verdict, requirement, wheel, quality, assumptions and provenance
///    sections;
///  * html_feasibility.cpp — a feasibility report's verdict sentence, probability of success and
///    remedies table;
///  * html_figures.cpp — the PNG figures embedded as data URIs, with their captions.
/// Every function returns HTML with the report's text escaped (HtmlEscape).
#include <nlohmann/json.hpp>
#include <string>

namespace tumbledock::report::internal {

/// A value as a reader sees it: strings as they are, null as "—", booleans as yes/no, floats
/// with six significant digits, arrays as [a, b].
std::string Text(const nlohmann::json& value);
/// HtmlEscape(Text(value)).
std::string Esc(const nlohmann::json& value);
/// A table "quantity | value | unit" of the scalars (and short vectors) of an object, nested
/// objects flattened ("a / b"); "" when there are none.
std::string NumbersTable(const nlohmann::json& object);

std::string VerdictSection(const nlohmann::json& result);
/// The verdict sentence (result.verdict_sentence) as the page's first line; "" without one.
std::string VerdictSentence(const nlohmann::json& result);
std::string SuccessProbability(const nlohmann::json& result);
std::string RemediesTable(const nlohmann::json& result);
std::string RequirementTable(const nlohmann::json& result);
std::string WheelRecommendation(const nlohmann::json& result);
/// Why it did not capture, one line: a simulation's diagnosis message, a campaign's reason_text,
/// a feasibility report's not_captured.diagnosis_text; "" when everything captured.
std::string DiagnosisLine(const nlohmann::json& result);
/// A part's quality gate beside its heading.
std::string QualityBadge(const nlohmann::json& part);
/// The model's assumptions and limits a reader must keep in mind (the same on every page).
std::string AssumptionsSection();
std::string ProvenanceSection(const nlohmann::json& report);

/// The figures named in `files` (values ending in .png), read from directory/sub and embedded;
/// `title` starts each image's alt text.
std::string Figures(const nlohmann::json& files, const std::string& directory,
                    const std::string& sub, const std::string& title);

}  // namespace tumbledock::report::internal
