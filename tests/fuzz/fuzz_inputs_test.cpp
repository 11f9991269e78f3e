// Replays the fuzz harnesses' committed inputs (fuzz/corpus/<kind>, fuzz/regressions/<kind>)
// through the entry functions the harnesses call (fuzz/fuzz_entries.h): no input may crash or
// let anything but the expected refusal escape. The seed corpus also pins the readers' answers:
// a committed study (good-*) loads, a malformed one (bad-*) is refused with ConfigError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entries.h"

namespace tumbledock::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> InputsOf(const std::string& folder) {
  std::vector<fs::path> inputs;
  const fs::path dir = fs::path(TUMBLEDOCK_SOURCE_DIR) / "fuzz" / folder;
  if (!fs::is_directory(dir)) return inputs;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) inputs.push_back(e.path());
  }
  return inputs;
}

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Outcome Read(Outcome (*entry)(const std::uint8_t*, std::size_t), const std::string& bytes) {
  return entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzInputs, StudyCorpusLoadsTheGoodAndRefusesTheBad) {
  const std::vector<fs::path> inputs = InputsOf("corpus/study");
  ASSERT_GE(inputs.size(), 20u) << "the seed corpus fuzz/corpus/study is missing";
  for (const fs::path& p : inputs) {
    const std::string name = p.filename().string();
    const bool good = name.rfind("good-", 0) == 0;
    ASSERT_TRUE(good || name.rfind("bad-", 0) == 0) << name << ": name it good-* or bad-*";
    EXPECT_EQ(Read(ReadStudyBytes, Bytes(p)), good ? Outcome::kAccepted : Outcome::kRejected)
        << name;
  }
}

// The whole malformed-study gallery (tests/cli/bad_studies, which the CLI tests run through
// `validate`) through the harness's entry in one process: in the sanitizer job (scripts/sanitize.sh)
// this is every malformed input under ASan + UBSan at the cost of one start-up, not 320.
TEST(FuzzInputs, EveryMalformedStudyOfTheGalleryIsRefused) {
  const fs::path dir = fs::path(TUMBLEDOCK_SOURCE_DIR) / "tests" / "cli" / "bad_studies";
  long refused = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json" || e.path().filename() == "manifest.json") continue;
    EXPECT_EQ(Read(ReadStudyBytes, Bytes(e.path())), Outcome::kRejected) << e.path().filename();
    ++refused;
  }
  EXPECT_GE(refused, 300);  // the gallery of issue 17 (≥ 200 asked)
}

TEST(FuzzInputs, JournalCorpusHoldsRecordsOfBothJournals) {
  const std::vector<fs::path> inputs = InputsOf("corpus/journal");
  ASSERT_GE(inputs.size(), 2u) << "the seed corpus fuzz/corpus/journal is missing";
  for (const fs::path& p : inputs) {
    EXPECT_EQ(Read(ReadJournalBytes, Bytes(p)), Outcome::kAccepted) << p.filename();
  }
}

// A saved crash input (scripts/fuzz.sh puts them there) may be accepted or refused; it may not
// crash or throw anything else. GoogleTest reports an escaping exception as a failure.
TEST(FuzzInputs, StudyRegressionsNeitherCrashNorThrow) {
  for (const fs::path& p : InputsOf("regressions/study")) {
    SCOPED_TRACE(p.filename().string());
    (void)Read(ReadStudyBytes, Bytes(p));
  }
}

TEST(FuzzInputs, JournalRegressionsNeitherCrashNorThrow) {
  for (const fs::path& p : InputsOf("regressions/journal")) {
    SCOPED_TRACE(p.filename().string());
    (void)Read(ReadJournalBytes, Bytes(p));
  }
}

}  // namespace
}  // namespace tumbledock::fuzz
