// report.html in a real browser (headless Chromium): it loads, shows the verdict first, and
// every figure decodes (naturalWidth > 0). The report itself has no script; the test appends a
// small one to a copy and reads its marker back from --dump-dom. Also: `tumbledock report DIR`
// regenerates the page without running, and refuses a folder without a valid report.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "run_tool.h"

namespace tumbledock::testing {
namespace {

std::string Chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

/// The DOM after load of `html_path` with the image probe appended.
std::string LoadedDom(const std::string& chromium, const std::string& html_path, const std::string& work) {
  std::string html = ReadText(html_path);
  const std::string probe =
      "<script>window.addEventListener('load',function(){var i=document.images,ok=0,bad=[];"
      "for(var k=0;k<i.length;k++){if(i[k].complete&&i[k].naturalWidth>0)ok++;else bad.push(k);}"
      "var m=document.createElement('pre');m.id='probe';m.textContent='IMAGES '+i.length+' OK '+ok+"
      "' BROKEN ['+bad.join(',')+'] VERDICT '+(document.getElementById('verdict')||{}).textContent;"
      "document.body.appendChild(m);});</script>";
  html.insert(html.rfind("</body>"), probe);
  const std::string probed = work + "/probed.html";
  {
    std::ofstream out(probed);
    out << html;
  }
  return Shell(chromium + " --headless --no-sandbox --disable-gpu --disable-background-networking "
               "--user-data-dir=" + work + "/profile --virtual-time-budget=5000 --dump-dom file://" + probed);
}

TEST(HtmlReportBrowser, FeasibilityReportLoadsWithVerdictAndNoBrokenImage) {
  const std::string dir = FreshDir("html-browser-feasibility");
  const ToolResult run =
      RunTool("run '" + SourcePath("tests/cli/studies/feasibility_small.json") + "' --quiet --threads 1 --out '" + dir + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string html = ReadText(dir + "/report.html");
  ASSERT_FALSE(html.empty());
  // Self-contained: no reference to anything but data: URIs.
  EXPECT_FALSE(std::regex_search(html, std::regex(R"((src|href)\s*=\s*"(?!data:))")));
  EXPECT_NE(html.find("&lt;b&gt;markup&lt;/b&gt; &amp; quotes &quot;"), std::string::npos);
  // The verdict in the page is the one in report.json, and comes before the first figure.
  const nlohmann::json report = nlohmann::json::parse(ReadText(dir + "/report.json"));
  const std::string verdict = report["result"]["verdict"].get<std::string>();
  EXPECT_LT(html.find("id=\"verdict\""), html.find("<img"));

  const std::string chromium = Chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "chromium not installed (scripts/install-deps.sh --with-browser installs it)";
  }
  const std::string dom = LoadedDom(chromium, dir + "/report.html", dir);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"(IMAGES (\d+) OK (\d+) BROKEN \[([0-9,]*)\] VERDICT ([^<]*))")))
      << "the page did not load or the probe did not run:\n" << dom.substr(0, 2000);
  const int images = std::stoi(m[1]);
  EXPECT_GE(images, 8) << "nominal figures (8) and Monte Carlo figures expected";
  EXPECT_EQ(std::stoi(m[2]), images) << "broken images: " << m[3];
  EXPECT_NE(m[4].str().find("Verdict: " + verdict), std::string::npos) << m[4];
}

TEST(HtmlReportBrowser, ReportCommandRegeneratesWithoutRunning) {
  const std::string dir = FreshDir("html-report-command");
  ASSERT_EQ(RunTool("run '" + SourcePath("studies/paper-nominal.json") + "' --quiet --out '" + dir + "'").exit_code, 0);
  std::filesystem::remove(dir + "/report.html");
  const auto before = std::filesystem::last_write_time(dir + "/report.json");
  const ToolResult r = RunTool("report '" + dir + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/report.html"));
  EXPECT_EQ(std::filesystem::last_write_time(dir + "/report.json"), before) << "report must not re-run";
  EXPECT_NE(ReadText(dir + "/report.html").find("paper-nominal"), std::string::npos);
}

TEST(HtmlReportBrowser, ReportCommandRefusesAFolderWithoutAValidReport) {
  const std::string empty = FreshDir("html-report-empty");
  ToolResult r = RunTool("report '" + empty + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("report.json does not exist"), std::string::npos) << r.output;
  {
    std::ofstream out(empty + "/report.json");
    out << R"({"kind": "simulation", "study": {}, "provenance": {}})";
  }
  r = RunTool("report '" + empty + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("result"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(empty + "/report.html"));
}

}  // namespace
}  // namespace tumbledock::testing
