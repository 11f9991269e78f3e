#pragma once
// Compares a committed report folder with one regenerated from the same study: the regression
// check that a refactor changed no number (scripts/check-reports.sh, ctest label `reports`).
//
// What is compared, file by file (paths relative to the folder, sub-folders included):
//   *.json   whole documents, recursively: same keys, same array lengths, strings, bools and null
//            exact, numbers by NumbersAgree; the pointers of NotReproducible() are skipped.
//   *.jsonl  line by line, each line a JSON document compared as above (same line count).
//   *.csv    header exact, then cell by cell (comma-separated), numbers by NumbersAgree.
//   *.dat    gnuplot tables: '#' lines exact, blank lines where they were, then cell by cell
//            (whitespace-separated), numbers by NumbersAgree.
// Not compared: report.html (embeds the provenance), *.png (renderer bytes) and *.gp (figure
// scripts, text not numbers): see SkippedExtensions(). A compared file present on one side
// only is a mismatch.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tumbledock::reports {

/// Relative tolerance of two numbers: the brief's 1e-12. A refactor that keeps every operation
/// reproduces the bits; this leaves room for a reordered sum (a few ulp, 2.2e-16 each) and
/// nothing that could be a change of model or algorithm.
inline constexpr double kRelativeTolerance = 1e-12;

/// Absolute floor of the tolerance, for values near zero, where a relative test against an
/// exact zero cannot pass. Every result is in SI; the near-zero values in the committed reports
/// are rounding noise of O(1) quantities (unit-vector components of 1.7e-14, a fit coefficient
/// of 4.4e-15, covariance cross terms of 1e-21, Riccati relative residuals of 2e-13), whose
/// noise after a reordered sum is a few ulp of 1 (≈ 4.5 ulp here); the smallest meaningful
/// value in any report is 7.9e-6 (a covariance diagonal, also ftol_rel = 1e-6), nine orders
/// above the floor.
inline constexpr double kAbsoluteFloor = 1e-15;

/// |a − b| ≤ max(kRelativeTolerance·max(|a|, |b|), kAbsoluteFloor).
bool NumbersAgree(double a, double b);

/// One difference: where (file and JSON pointer, or file, line and column), both values as text
/// ("(absent)" when one side has none) and what differs.
struct Mismatch {
  std::string where;
  std::string committed;
  std::string regenerated;
  std::string what;
};

/// A value that legitimately differs between two runs of the same study (measured by running
/// each study twice into two folders): a file name (`report.json`, any folder depth; `*` for
/// every JSON document), a JSON pointer pattern in which `*` stands for exactly one segment and
/// which skips the whole subtree it names, and why.
struct IgnoreRule {
  std::string file;
  std::string pointer;
  std::string reason;
};

/// The explicit list of not-reproducible values; nothing else is skipped.
const std::vector<IgnoreRule>& NotReproducible();

/// File extensions not compared, with the reason (for the tool's summary).
const std::vector<std::pair<std::string, std::string>>& SkippedExtensions();

/// True when `pointer` (e.g. "/provenance/threads") lies in the subtree named by `pattern`
/// (e.g. "/provenance", "/parts/*/elapsed_s").
bool PointerMatches(const std::string& pattern, const std::string& pointer);

/// Recursive comparison; `where` prefixes every reported location (a file name), `ignored` are
/// pointer patterns relative to these documents' root.
std::vector<Mismatch> CompareJson(const nlohmann::json& committed, const nlohmann::json& regenerated,
                                  const std::vector<std::string>& ignored = {},
                                  const std::string& where = "");

/// The rules of NotReproducible() that apply to a file of this name.
std::vector<std::string> IgnoredPointersFor(const std::string& file_name);

/// Compares two files by their extension (.json, .jsonl, .csv, .dat); `label` names the file in
/// the report. A file that does not parse is a mismatch, not an exception.
std::vector<Mismatch> CompareFiles(const std::filesystem::path& committed,
                                   const std::filesystem::path& regenerated, const std::string& label);

/// Every compared file of the two folders (see the header comment).
struct FolderComparison {
  std::vector<Mismatch> mismatches;
  int files_compared = 0;
  int files_skipped = 0;  ///< present, not compared (SkippedExtensions)
};
FolderComparison CompareFolders(const std::filesystem::path& committed,
                                const std::filesystem::path& regenerated);

}  // namespace tumbledock::reports
