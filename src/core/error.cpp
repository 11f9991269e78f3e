#include "core/error.h"

#include <sstream>

namespace tumbledock {

std::string FormatIssues(const std::vector<ConfigIssue>& issues) {
  std::ostringstream out;
  for (std::size_t i = 0; i < issues.size(); ++i) {
    const ConfigIssue& issue = issues[i];
    if (i > 0) out << '\n';
    if (!issue.file.empty()) out << issue.file << ": ";
    out << (issue.json_pointer.empty() ? std::string("(document)") : issue.json_pointer) << ": "
        << issue.message;
  }
  return out.str();
}

ConfigError::ConfigError(std::vector<ConfigIssue> issues)
    : std::runtime_error(FormatIssues(issues)), issues_(std::move(issues)) {}

ConfigError::ConfigError(std::string file, std::string json_pointer, std::string message)
    : ConfigError(std::vector<ConfigIssue>{
          ConfigIssue{std::move(file), std::move(json_pointer), std::move(message)}}) {}

void FailCheck(const char* condition, const char* file, int line, const std::string& detail) {
  std::ostringstream out;
  out << "internal check failed: " << condition << " at " << file << ':' << line;
  if (!detail.empty()) out << " (" << detail << ')';
  throw InternalError(out.str());
}

}  // namespace tumbledock
