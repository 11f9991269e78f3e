// `tumbledock report DIR`: regenerates DIR/report.html from DIR/report.json and the figures
// beside it, without running anything.
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "report/html_report.h"

namespace tumbledock::app {

int Report(const std::string& directory, bool quiet) {
  report::WriteHtmlReport(directory);  // ConfigError (exit 2) for a missing or invalid report
  if (!quiet) {
    std::cerr << "wrote " << (std::filesystem::path(directory) / report::kHtmlReportFile).string()
              << "\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::app
