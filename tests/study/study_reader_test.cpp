// StudyReader's integers: range-checked as written, before any cast (issue 17: a fit degree of
// 4294967298 was cast to int first and used as 2; the largest uint64 seed read as −1).
#include "study/study_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace tumbledock::study {
namespace {

using nlohmann::json;

/// The messages of the issues `read` adds for the document {"n": <literal>}.
template <typename Read>
std::string IssuesOf(const std::string& literal, Read read) {
  const json document = json::parse(R"({"n": )" + literal + "}");
  StudyReader reader("r.json", document);
  read(reader);
  try {
    reader.ThrowIfIssues();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyReaderInteger, ValueAboveIntIsRefusedNotWrapped) {
  int value = -1;
  const std::string issues = IssuesOf("4294967298", [&](StudyReader& r) {
    value = r.SmallInteger("/n", 2, Bounds::Closed(0, 12));
  });
  EXPECT_NE(issues.find("r.json: /n: expected an integer in 0..12, got 4294967298"),
            std::string::npos) << issues;
  EXPECT_EQ(value, 2);  // the fallback, not the wrapped value, and an issue was raised
}

TEST(StudyReaderInteger, SmallIntegerWithoutBoundsStaysWithinInt) {
  const std::string issues =
      IssuesOf("4294967297", [](StudyReader& r) { r.SmallInteger("/n", 1); });
  EXPECT_NE(issues.find("/n: expected an integer in -2147483647..2147483647, got 4294967297"),
            std::string::npos) << issues;
}

TEST(StudyReaderInteger, LargestUint64IsNamedAsTooLargeNotNegative) {
  const std::string issues = IssuesOf("18446744073709551615", [](StudyReader& r) {
    r.Integer("/n", 1, Bounds::Closed(0, 9.0e15));
  });
  EXPECT_NE(issues.find("expected an integer in 0..9000000000000000, got 18446744073709551615"),
            std::string::npos) << issues;
}

TEST(StudyReaderInteger, UnboundedIntegerMustBeExactAsADouble) {
  EXPECT_NE(IssuesOf("18446744073709551615", [](StudyReader& r) { r.Integer("/n", 1); })
                .find("≤ 9007199254740992"),
            std::string::npos);
  EXPECT_NE(IssuesOf("-9223372036854775808", [](StudyReader& r) { r.Integer("/n", 1); })
                .find("≥ -9007199254740992"),
            std::string::npos);
  long value = 0;
  EXPECT_EQ(IssuesOf("9007199254740992", [&](StudyReader& r) { value = r.Integer("/n", 1); }), "");
  EXPECT_EQ(value, 9007199254740992L);
}

TEST(StudyReaderInteger, BoundsAreInclusiveAndExclusiveAsStated) {
  EXPECT_EQ(IssuesOf("12", [](StudyReader& r) { r.Integer("/n", 1, Bounds::Closed(0, 12)); }), "");
  EXPECT_NE(IssuesOf("0", [](StudyReader& r) { r.Integer("/n", 1, Bounds::Positive()); })
                .find("expected an integer ≥ 1, got 0"),
            std::string::npos);
  EXPECT_NE(IssuesOf("13", [](StudyReader& r) { r.Integer("/n", 1, Bounds::Closed(0, 12)); })
                .find("in 0..12, got 13"),
            std::string::npos);
}

TEST(StudyReaderInteger, NonIntegralNumbersAreRefused) {
  for (const char* literal : {"2.5", "2.0", "1e3", "\"2\"", "null", "[2]"}) {
    EXPECT_NE(IssuesOf(literal, [](StudyReader& r) { r.Integer("/n", 1); })
                  .find("/n: expected an integer, got"),
              std::string::npos) << literal;
  }
}

}  // namespace
}  // namespace tumbledock::study
