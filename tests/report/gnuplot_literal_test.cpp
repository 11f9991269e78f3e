// GnuplotLiteral against gnuplot itself (the oracle): whatever a study's text holds, gnuplot
// reads the literal back as that text (control characters as spaces, ' as ’) and runs nothing.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "report/gnuplot.h"

namespace tumbledock::report {
namespace {

namespace fs = std::filesystem;

/// Runs `script` with gnuplot in `dir`; returns what it printed (print writes to stderr).
std::string RunScript(const fs::path& dir, const std::string& script) {
  std::ofstream(dir / "t.gp") << script;
  const std::string command = "cd '" + dir.string() + "' && gnuplot t.gp 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while (pipe != nullptr && (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    out.append(buffer.data(), n);
  }
  if (pipe != nullptr) ::pclose(pipe);
  return out;
}

TEST(GnuplotLiteral, QuotesDoubledAndControlCharactersBlanked) {
  EXPECT_EQ(GnuplotLiteral("plain"), "'plain'");
  EXPECT_EQ(GnuplotLiteral("it's"), "'it\u2019s'");
  EXPECT_EQ(GnuplotLiteral("'"), "'\u2019'");
  EXPECT_EQ(GnuplotLiteral(std::string("a\nb\rc\td\0e\x7f", 10)), "'a b c d e '");
  EXPECT_EQ(GnuplotTitle("t"), "set title 't' noenhanced\n");
}

TEST(GnuplotLiteral, GnuplotReadsTheTextBackAndRunsNothing) {
  const fs::path dir = fs::path(TUMBLEDOCK_BINARY_DIR) / "test-output" / "gnuplot-literal";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string texts[] = {
      "plain name",
      "`touch canary_bt`",
      "\" . system(\"touch canary_dq\") . \"",
      "' . system('touch canary_sq') . '",
      "'",
      "''",
      "x\nsystem \"touch canary_nl\"\nprint 'y",
      "m @macro {^_&} \\n \\\\ $1",
      "ünïcødé ω_crit",
  };
  // A macro that would run a command if `@macro` were expanded.
  std::string script = "macro = \"system('touch canary_macro')\"\n";
  for (const std::string& t : texts) script += "print " + GnuplotLiteral(t) + "\n";
  std::string expected;
  for (const std::string& t : texts) {
    for (const char c : t) {
      expected += static_cast<unsigned char>(c) < 0x20 ? std::string(" ")
                  : c == '\''                          ? std::string("\u2019")
                                                       : std::string(1, c);
    }
    expected += "\n";
  }
  EXPECT_EQ(RunScript(dir, script), expected);
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().rfind("canary", 0), 0u) << "ran: " << e.path();
  }
}

}  // namespace
}  // namespace tumbledock::report
