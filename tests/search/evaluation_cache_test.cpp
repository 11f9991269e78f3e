// The restart journal's line reader (search/evaluation_cache.h): a line it wrote reads back bit
// for bit; a line that is not one is refused by the result (false), never by a crash or throw.
#include "search/evaluation_cache.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tumbledock::search {
namespace {

using nlohmann::json;

std::vector<std::string> Lines(const CachedAnswer& answer, const std::string& key) {
  std::vector<std::string> lines;
  EvaluationCache writer([&lines](const std::string& line) { lines.push_back(line); });
  writer.Record(key, answer);
  return lines;
}

TEST(EvaluationCache, ReadsBackWhatItWrote) {
  json detail = {{"reason", "none"}};
  for (int i = 0; i < 20; ++i) detail = json::array({detail});  // nested, but far from the limit
  const std::string key = EvaluationCache::Key("objective", {0.5, -2.0});
  const std::vector<std::string> lines = Lines({1.25, false, true, detail}, key);
  ASSERT_EQ(lines.size(), 1u);
  EvaluationCache reader;
  ASSERT_TRUE(reader.Load(lines[0]));
  const std::optional<CachedAnswer> a = reader.Find(key);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->value, 1.25);
  EXPECT_FALSE(a->failed);
  EXPECT_TRUE(a->stop);
  EXPECT_EQ(a->detail, detail);
}

// 0x81 is a CBOR array of one item: 200 000 of them made nlohmann's recursive CBOR reader
// overflow the stack (issue 17, fuzz/regressions/journal/restart-deep-cbor.jsonl).
TEST(EvaluationCache, RefusesAnAnswerNestedTooDeep) {
  std::string hex;
  for (int i = 0; i < 200000; ++i) hex += "81";
  hex += "00";
  EvaluationCache reader;
  EXPECT_FALSE(reader.Load(json{{"key", "k"}, {"answer", hex}}.dump()));
  EXPECT_EQ(reader.Size(), 0);
}

TEST(EvaluationCache, RefusesTornAndForeignLines) {
  const std::string line =
      Lines({1.0, false, false, json::object()}, EvaluationCache::Key("f", {1.0}))[0];
  EvaluationCache reader;
  EXPECT_FALSE(reader.Load(line.substr(0, line.size() / 2)));  // torn
  EXPECT_FALSE(reader.Load(R"({"key":"k","answer":"zz"})"));     // not hex
  EXPECT_FALSE(reader.Load(R"({"key":"k","answer":"a0"})"));     // an empty map: no value
  EXPECT_FALSE(reader.Load(R"({"restart_journal":1,"study":{}})"));  // the journal's header
  EXPECT_EQ(reader.Size(), 0);
}

}  // namespace
}  // namespace tumbledock::search
