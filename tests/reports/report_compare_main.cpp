// report_compare COMMITTED REGENERATED: compares two report folders (or two files of the same
// kind) as report_compare.h describes; prints every mismatch with its location and both values.
// Exit codes: 0 identical within tolerance, 1 mismatches, 2 usage error.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "report_compare.h"

namespace {

namespace fs = std::filesystem;
using tumbledock::reports::Mismatch;

int Usage() {
  std::cerr << "usage: report_compare [--max-print N] COMMITTED REGENERATED\n"
               "       report_compare --list-ignored\n"
               "COMMITTED and REGENERATED are two report folders or two files (.json, .jsonl, .csv, .dat).\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace reports = tumbledock::reports;
  std::vector<std::string> paths;
  long max_print = -1;  // all
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--list-ignored") {
      for (const reports::IgnoreRule& rule : reports::NotReproducible())
        std::cout << rule.file << " " << rule.pointer << "  (" << rule.reason << ")\n";
      for (const auto& [ext, reason] : reports::SkippedExtensions())
        std::cout << "*" << ext << " not compared  (" << reason << ")\n";
      std::cout << "tolerance: |a - b| <= max(" << reports::kRelativeTolerance << " * max(|a|, |b|), "
                << reports::kAbsoluteFloor << ")\n";
      return 0;
    }
    if (arg == "--max-print" && i + 1 < argc) {
      max_print = std::strtol(argv[++i], nullptr, 10);
    } else if (!arg.empty() && arg[0] == '-') {
      return Usage();
    } else {
      paths.push_back(arg);
    }
  }
  if (paths.size() != 2) return Usage();
  const fs::path committed = paths[0], regenerated = paths[1];

  std::vector<Mismatch> mismatches;
  std::string summary;
  if (fs::is_directory(committed) || fs::is_directory(regenerated)) {
    const reports::FolderComparison c = reports::CompareFolders(committed, regenerated);
    mismatches = c.mismatches;
    summary = std::to_string(c.files_compared) + " files compared, " + std::to_string(c.files_skipped) +
              " not compared (.html, .png, .gp)";
  } else if (fs::is_regular_file(committed) && fs::is_regular_file(regenerated)) {
    mismatches = reports::CompareFiles(committed, regenerated, committed.filename().string());
    summary = "1 file compared";
  } else {
    std::cerr << "report_compare: " << (fs::exists(committed) ? regenerated : committed) << " does not exist\n";
    return 2;
  }

  long printed = 0;
  for (const Mismatch& m : mismatches) {
    if (max_print >= 0 && printed >= max_print) break;
    std::cout << "  " << m.where << ": committed " << m.committed << ", regenerated " << m.regenerated << " ("
              << m.what << ")\n";
    ++printed;
  }
  if (printed < static_cast<long>(mismatches.size()))
    std::cout << "  ... and " << mismatches.size() - printed << " more\n";
  std::cout << "report_compare: " << committed.string() << " vs " << regenerated.string() << ": "
            << (mismatches.empty() ? std::string("ok") : std::to_string(mismatches.size()) + " mismatches") << " ("
            << summary << ")\n";
  return mismatches.empty() ? 0 : 1;
}
