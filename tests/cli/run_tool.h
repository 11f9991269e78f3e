#pragma once
// Runs the built `tumbledock` executable as a user would, capturing its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tumbledock::testing {

struct ToolResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline std::string ToolPath() { return std::string(TUMBLEDOCK_BINARY_DIR) + "/tumbledock"; }
inline std::string SourcePath(const std::string& relative) {
  return std::string(TUMBLEDOCK_SOURCE_DIR) + "/" + relative;
}

/// Runs a shell command line, stderr with stdout.
inline ToolResult RunCommand(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  ToolResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline ToolResult RunTool(const std::string& arguments) {
  return RunCommand(ToolPath() + " " + arguments);
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh empty folder under the build tree for one test's outputs.
inline std::string FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(TUMBLEDOCK_BINARY_DIR) / "test-output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace tumbledock::testing
