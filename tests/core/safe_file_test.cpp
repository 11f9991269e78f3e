// core/safe_file.h and WriteFileAtomically: a planted link is replaced, never written through; a
// temporary name is never reused; a failed write names the reason and leaves no temporary file;
// reads inside a folder never leave it; a file read line by line gives every complete line with
// its offset, across the reader's blocks, and no torn last line.
#include "core/safe_file.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace tumbledock {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  const fs::path dir = fs::path(TUMBLEDOCK_BINARY_DIR) / "test-output" / ("safe-file-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

long Entries(const std::string& dir) {
  return std::distance(fs::directory_iterator(dir), fs::directory_iterator());
}

TEST(SafeFile, AnAtomicWriteReplacesALinkAndLeavesItsTarget) {
  const std::string dir = Fresh("replace");
  Write(dir + "/target", "precious");
  fs::create_symlink(dir + "/target", dir + "/report.json");
  WriteFileAtomically(dir + "/report.json", "new");
  EXPECT_EQ(Read(dir + "/target"), "precious");
  EXPECT_FALSE(fs::is_symlink(dir + "/report.json"));
  EXPECT_EQ(Read(dir + "/report.json"), "new");
  EXPECT_EQ(Entries(dir), 2);  // no temporary file left
}

TEST(SafeFile, TemporaryNamesDifferAndAnUncommittedOneIsRemoved) {
  const std::string dir = Fresh("names");
  std::string first;
  {
    const TemporaryFile a(dir + "/x");
    const TemporaryFile b(dir + "/x");
    EXPECT_NE(a.path(), b.path());
    EXPECT_EQ(a.path().rfind(dir + "/x.tmp.", 0), 0u) << a.path();
    first = a.path();
    EXPECT_TRUE(fs::exists(first));
  }
  EXPECT_FALSE(fs::exists(first));
  EXPECT_EQ(Entries(dir), 0);
}

TEST(SafeFile, OpeningALinkIsRefusedAsInput) {
  const std::string dir = Fresh("open");
  Write(dir + "/target", "precious");
  fs::create_symlink(dir + "/target", dir + "/cases.jsonl");
  try {
    OpenNoFollow(dir + "/cases.jsonl", O_WRONLY);
    FAIL() << "a link was opened";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadRegularFile(dir + "/cases.jsonl"), ConfigError);
  EXPECT_THROW(TruncateRegularFile(dir + "/cases.jsonl", 0), ConfigError);
  EXPECT_EQ(Read(dir + "/target"), "precious");
  EXPECT_FALSE(ReadRegularFile(dir + "/absent").has_value());
}

TEST(SafeFile, LinesAreReadWithTheirOffsetsAcrossBlocksAndATornTailIsLeftOut) {
  const std::string dir = Fresh("lines");
  // Lines longer than the reader's 1 MiB block, short ones and an empty one, then a torn tail.
  const std::vector<std::string> lines{"a", std::string(1500000, 'b'), "", "ccc",
                                       std::string(700000, 'd')};
  std::string text;
  std::vector<off_t> offsets;
  for (const std::string& l : lines) {
    offsets.push_back(static_cast<off_t>(text.size()));
    text += l + "\n";
  }
  Write(dir + "/journal", text + "torn");
  std::vector<std::string> seen;
  std::vector<off_t> seen_at;
  std::string tail;
  const std::optional<off_t> size = ForEachLineOfRegularFile(
      dir + "/journal",
      [&](const std::string& l, off_t at) {
        seen.push_back(l);
        seen_at.push_back(at);
        return true;
      },
      &tail);
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(tail, "torn");  // the unterminated last line, only to a caller that asks
  EXPECT_EQ(*size, static_cast<off_t>(text.size() + 4));
  EXPECT_EQ(seen, lines);
  EXPECT_EQ(seen_at, offsets);
  // Stopped by the callback: nothing after the line it refused.
  long calls = 0;
  tail = "unchanged";
  ForEachLineOfRegularFile(
      dir + "/journal", [&](const std::string&, off_t) { return ++calls < 2; }, &tail);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(tail, "unchanged");  // stopped before the end: no tail is read
  EXPECT_FALSE(ForEachLineOfRegularFile(dir + "/absent", [](const std::string&, off_t) {
                 return true;
               }).has_value());
  fs::create_symlink(dir + "/journal", dir + "/link");
  EXPECT_THROW(ForEachLineOfRegularFile(dir + "/link", [](const std::string&, off_t) { return true; }),
               ConfigError);
}

// The file-size limit stands in for a full disk: write(2) fails with EFBIG once SIGXFSZ is ignored.
TEST(SafeFile, AFailedWriteSaysWhyAndLeavesNoTemporaryFile) {
  const std::string dir = Fresh("full");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    WriteFileAtomically(dir + "/big", std::string(100000, 'x'));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, previous);
  EXPECT_NE(message.find("cannot write " + dir + "/big.tmp."), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(Entries(dir), 0);
}

TEST(SafeFile, AReadInsideAFolderNeverLeavesIt) {
  const std::string dir = Fresh("inside");
  fs::create_directories(dir + "/run/part");
  Write(dir + "/run/part/a.png", "inside");
  Write(dir + "/outside.png", "outside");
  fs::create_symlink("../outside.png", dir + "/run/link.png");
  fs::create_symlink("..", dir + "/run/up");
  std::string why;
  EXPECT_EQ(ReadFileInside(dir + "/run", "part/a.png", &why).value_or(why), "inside");
  for (const std::string& name : {std::string("../outside.png"), dir + "/outside.png",
                                  std::string("link.png"), std::string("up/outside.png"),
                                  std::string("part/../../outside.png")}) {
    EXPECT_FALSE(ReadFileInside(dir + "/run", name, &why).has_value()) << name;
    EXPECT_FALSE(why.empty()) << name;
  }
  EXPECT_FALSE(ReadFileInside(dir + "/run", "part/absent.png", &why).has_value());
  EXPECT_EQ(why, kMissing);
}

}  // namespace
}  // namespace tumbledock
