#pragma once
/// The three error channels (STYLE.md):
///  1. bad input -> ConfigError (the CLI maps it to exit code 2),
///  2. expected numerical outcomes -> status values in results (never exceptions),
///  3. bugs -> TUMBLEDOCK_CHECK, an always-on check that throws InternalError.
#include <stdexcept>
#include <string>
#include <vector>

namespace tumbledock {

/// One violated rule of an input: where (file, JSON pointer), what was found, what was expected.
struct ConfigIssue {
  std::string file;          ///< input file, or "" when not from a file
  std::string json_pointer;  ///< RFC 6901 pointer into the file, "" for the whole document
  std::string message;       ///< the rule broken, the value seen, and the fix where there is one
};

/// Bad input or configuration. Carries every issue found, not just the first.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigIssue> issues);
  ConfigError(std::string file, std::string json_pointer, std::string message);
  const std::vector<ConfigIssue>& issues() const { return issues_; }

 private:
  std::vector<ConfigIssue> issues_;
};

/// Formats issues as "file: /pointer: message" lines.
std::string FormatIssues(const std::vector<ConfigIssue>& issues);

/// A broken internal invariant (a bug in tumbledock, not in the input).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void FailCheck(const char* condition, const char* file, int line,
                            const std::string& detail);

}  // namespace tumbledock

/// Always-on invariant check (also in Release builds). `detail` is any expression
/// convertible to std::string that says which values broke it.
#define TUMBLEDOCK_CHECK(cond, detail)                                         \
  do {                                                                         \
    if (!(cond)) ::tumbledock::FailCheck(#cond, __FILE__, __LINE__, (detail)); \
  } while (false)
