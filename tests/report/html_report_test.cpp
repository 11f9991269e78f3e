// report.html building blocks: escaping, base64 (RFC 4648 test vectors, an independent source)
// and the self-containedness of a rendered report.
#include "report/html_report.h"

#include <gtest/gtest.h>

#include <regex>

namespace tumbledock::report {
namespace {

TEST(HtmlEscape, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(HtmlEscape("N·m·s"), "N·m·s");  // UTF-8 passes through
}

TEST(Base64, Rfc4648TestVectors) {
  // RFC 4648, section 10.
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

nlohmann::json MinimalReport() {
  return {{"kind", "feasibility"},
          {"study", {{"name", "x<y>"}, {"description", "<script>alert(1)</script>"}}},
          {"provenance", {{"git_commit", "abc"}, {"seed", 7}, {"study_file", "s.json"}}},
          {"result",
           {{"verdict", "marginal"},
            {"verdict_reason", "margin below 0.1: thrust_per_axis"},
            {"requirements",
             {{{"name", "thrust_per_axis"}, {"required", 19.0}, {"available", 20.0},
               {"unit", "N"}, {"margin", 0.05}, {"status", "marginal"}, {"set_by", "nominal"}}}},
            {"parts",
             {{"nominal", {{"directory", "nominal"}, {"summary", {{"peak_thrust_N", 19.0}}},
                           {"files", {{"thrust", "thrust.png"}}}}}}}}}};
}

TEST(RenderHtmlReport, VerdictFirstEscapedAndSelfContained) {
  const std::string html = RenderHtmlReport(MinimalReport(), "/nonexistent-dir");
  // The verdict comes before the requirement table and any part.
  const std::size_t verdict = html.find("id=\"verdict\"");
  ASSERT_NE(verdict, std::string::npos);
  EXPECT_LT(verdict, html.find("<h2>Requirements</h2>"));
  EXPECT_LT(html.find("<h2>Requirements</h2>"), html.find("Part: nominal"));
  EXPECT_NE(html.find("Verdict: marginal"), std::string::npos);
  // Text from the report is escaped: no live script, no raw tag.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(html.find("x&lt;y&gt;"), std::string::npos);
  // A missing figure is said in text, never a broken <img>.
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("nominal/thrust.png is missing"), std::string::npos);
  // Nothing external: no src/href other than data: URIs.
  const std::regex external(R"((src|href)\s*=\s*"(?!data:))");
  EXPECT_FALSE(std::regex_search(html, external));
  // The unit of a number comes from its key's suffix.
  EXPECT_NE(html.find("<td>peak_thrust_N</td><td class=\"num\">19</td><td>N</td>"),
            std::string::npos);
}

TEST(RenderHtmlReport, VerdictSentenceFirstThenProbabilityAndRemedies) {
  nlohmann::json report = MinimalReport();
  nlohmann::json& r = report["result"];
  r["verdict_sentence"] = "Marginal (normal confidence): P(success) = 0.5 <x>";
  r["probability_of_success"] = {
      {"estimate", 0.5}, {"lower_95", 0.29}, {"upper_95", 0.71},
      {"successes", 12}, {"cases", 24},      {"failures_by_cause", {{"wheel_momentum", 12}}}};
  r["remedies"] = {{"cheapest", "debris_spin_max"},
                   {"cheapest_text", "debris spin at most 6 deg/s (now 8)"},
                   {"rows",
                    {{{"remedy", "debris_spin_max"}, {"value", 6.0}, {"unit", "deg/s"}},
                     {{"remedy", "misalignment_max"},
                      {"value", nullptr},
                      {"found_by", "the boundary part was skipped"}}}}};
  const std::string html = RenderHtmlReport(report, "/nonexistent-dir");
  // The sentence is the page's first line, escaped; the probability and remedies follow the
  // requirements.
  const std::size_t sentence = html.find("id=\"verdict-sentence\"");
  ASSERT_NE(sentence, std::string::npos);
  EXPECT_LT(sentence, html.find("<h1>"));
  EXPECT_NE(html.find("P(success) = 0.5 &lt;x&gt;"), std::string::npos);
  EXPECT_LT(html.find("<h2>Requirements</h2>"), html.find("<h2>Probability of success</h2>"));
  EXPECT_LT(html.find("<h2>Probability of success</h2>"), html.find("id=\"remedies\""));
  EXPECT_NE(html.find("12 of 24 Monte Carlo cases"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"good\"><td>debris_spin_max"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"warn\"><td>misalignment_max"), std::string::npos);
  EXPECT_NE(html.find("Cheapest remedy: <b>debris spin at most 6 deg/s (now 8)</b>"),
            std::string::npos);
}

}  // namespace
}  // namespace tumbledock::report
