#include "report_compare.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

namespace tumbledock::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kAbsent = "(absent)";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> SplitPointer(const std::string& pointer) {
  std::vector<std::string> segments;
  if (pointer.empty()) return segments;
  std::size_t start = 1;  // a pointer starts with '/'
  while (true) {
    const std::size_t slash = pointer.find('/', start);
    segments.push_back(pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return segments;
}

/// RFC 6901 escaping of one reference token.
std::string EscapeToken(const std::string& token) {
  std::string out;
  for (const char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

bool IsIgnored(const std::vector<std::string>& ignored, const std::string& pointer) {
  return std::any_of(ignored.begin(), ignored.end(),
                     [&](const std::string& pattern) { return PointerMatches(pattern, pointer); });
}

/// Values as text with every digit (nlohmann writes doubles round-trip exact).
std::string Text(const json& value) { return value.dump(); }

bool IsInteger(const json& v) { return v.is_number_integer() || v.is_number_unsigned(); }

class JsonComparer {
 public:
  JsonComparer(const std::vector<std::string>& ignored, std::string where, std::vector<Mismatch>& out)
      : ignored_(ignored), where_(std::move(where)), out_(out) {}

  void Compare(const json& a, const json& b, const std::string& pointer) {
    if (IsIgnored(ignored_, pointer)) return;
    if (a.is_number() && b.is_number()) {
      CompareNumbers(a, b, pointer);
      return;
    }
    if (a.type() != b.type()) {
      Add(pointer, Text(a), Text(b), std::string("type ") + a.type_name() + " vs " + b.type_name());
      return;
    }
    if (a.is_object()) {
      for (auto it = a.begin(); it != a.end(); ++it) {
        const std::string child = pointer + "/" + EscapeToken(it.key());
        const auto other = b.find(it.key());
        if (other == b.end()) {
          if (!IsIgnored(ignored_, child)) Add(child, Text(it.value()), kAbsent, "key missing in the regenerated report");
        } else {
          Compare(it.value(), *other, child);
        }
      }
      for (auto it = b.begin(); it != b.end(); ++it) {
        const std::string child = pointer + "/" + EscapeToken(it.key());
        if (!a.contains(it.key()) && !IsIgnored(ignored_, child))
          Add(child, kAbsent, Text(it.value()), "key not in the committed report");
      }
    } else if (a.is_array()) {
      if (a.size() != b.size())
        Add(pointer, std::to_string(a.size()) + " elements", std::to_string(b.size()) + " elements",
            "array length");
      const std::size_t common = std::min(a.size(), b.size());
      for (std::size_t i = 0; i < common; ++i) Compare(a[i], b[i], pointer + "/" + std::to_string(i));
    } else if (a != b) {  // string, boolean, null: exact
      Add(pointer, Text(a), Text(b), "value");
    }
  }

 private:
  void CompareNumbers(const json& a, const json& b, const std::string& pointer) {
    if (IsInteger(a) && IsInteger(b)) {  // exact, without a round trip through double
      if (a != b) Add(pointer, Text(a), Text(b), "integer");
      return;
    }
    const double x = a.get<double>(), y = b.get<double>();
    if (!NumbersAgree(x, y)) {
      std::ostringstream what;
      what.precision(3);
      what << "number, |difference| " << std::fabs(x - y);
      if (x != 0.0 || y != 0.0) what << ", relative " << std::fabs(x - y) / std::max(std::fabs(x), std::fabs(y));
      Add(pointer, Text(a), Text(b), what.str());
    }
  }

  void Add(const std::string& pointer, std::string a, std::string b, std::string what) {
    out_.push_back({where_ + (pointer.empty() ? "" : "#" + pointer), std::move(a), std::move(b), std::move(what)});
  }

  const std::vector<std::string>& ignored_;
  std::string where_;
  std::vector<Mismatch>& out_;
};

std::string FileName(const std::string& label) { return fs::path(label).filename().string(); }

std::vector<Mismatch> CompareJsonText(const std::string& a, const std::string& b, const std::string& label) {
  std::vector<Mismatch> out;
  json ja, jb;
  try {
    ja = json::parse(a);
  } catch (const json::exception& e) {
    return {{label, "(does not parse)", "", e.what()}};
  }
  try {
    jb = json::parse(b);
  } catch (const json::exception& e) {
    return {{label, "", "(does not parse)", e.what()}};
  }
  return CompareJson(ja, jb, IgnoredPointersFor(FileName(label)), label);
}

std::vector<Mismatch> CompareJsonLines(const std::string& a, const std::string& b, const std::string& label) {
  std::vector<Mismatch> out;
  const std::vector<std::string> la = SplitLines(a), lb = SplitLines(b);
  if (la.size() != lb.size())
    out.push_back({label, std::to_string(la.size()) + " lines", std::to_string(lb.size()) + " lines", "line count"});
  const std::size_t common = std::min(la.size(), lb.size());
  for (std::size_t i = 0; i < common; ++i) {
    const std::vector<Mismatch> line =
        CompareJsonText(la[i], lb[i], label + ":" + std::to_string(i + 1));
    out.insert(out.end(), line.begin(), line.end());
  }
  return out;
}

bool ParseNumber(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE;
}

std::vector<std::string> SplitCells(const std::string& line, bool csv) {
  std::vector<std::string> cells;
  if (csv) {
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
  } else {
    std::istringstream in(line);
    std::string cell;
    while (in >> cell) cells.push_back(cell);
  }
  return cells;
}

/// CSV (header line, then rows) and gnuplot .dat tables ('#' comments, blank block separators).
std::vector<Mismatch> CompareTable(const std::string& a, const std::string& b, const std::string& label, bool csv) {
  std::vector<Mismatch> out;
  const std::vector<std::string> la = SplitLines(a), lb = SplitLines(b);
  if (la.size() != lb.size())
    out.push_back({label, std::to_string(la.size()) + " lines", std::to_string(lb.size()) + " lines", "line count"});
  std::vector<std::string> header;
  const std::size_t common = std::min(la.size(), lb.size());
  for (std::size_t i = 0; i < common; ++i) {
    const std::string where = label + ":" + std::to_string(i + 1);
    const bool text_line = (csv && i == 0) || (!csv && (la[i].empty() || la[i][0] == '#'));
    if (text_line) {
      if (la[i] != lb[i]) out.push_back({where, la[i], lb[i], csv ? "header" : "comment or blank line"});
      if (csv && i == 0) header = SplitCells(la[i], true);
      continue;
    }
    const std::vector<std::string> ca = SplitCells(la[i], csv), cb = SplitCells(lb[i], csv);
    if (ca.size() != cb.size())
      out.push_back({where, std::to_string(ca.size()) + " cells", std::to_string(cb.size()) + " cells", "cell count"});
    for (std::size_t c = 0; c < std::min(ca.size(), cb.size()); ++c) {
      if (ca[c] == cb[c]) continue;
      const std::string column = c < header.size() ? header[c] : std::to_string(c + 1);
      double x = 0.0, y = 0.0;
      if (ParseNumber(ca[c], x) && ParseNumber(cb[c], y)) {
        if (!NumbersAgree(x, y)) out.push_back({where + " column " + column, ca[c], cb[c], "number"});
      } else {
        out.push_back({where + " column " + column, ca[c], cb[c], "text"});
      }
    }
  }
  return out;
}

enum class Kind { kJson, kJsonLines, kCsv, kDat, kSkipped, kUnknown };

Kind KindOf(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".json") return Kind::kJson;
  if (ext == ".jsonl") return Kind::kJsonLines;
  if (ext == ".csv") return Kind::kCsv;
  if (ext == ".dat") return Kind::kDat;
  for (const auto& [skipped, reason] : SkippedExtensions())
    if (ext == skipped) return Kind::kSkipped;
  return Kind::kUnknown;
}

std::set<std::string> FilesUnder(const fs::path& dir) {
  std::set<std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).generic_string());
  return files;
}

}  // namespace

bool NumbersAgree(double a, double b) {
  if (a == b) return true;  // also equal infinities
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  const double tolerance = std::max(kRelativeTolerance * std::max(std::fabs(a), std::fabs(b)), kAbsoluteFloor);
  return std::fabs(a - b) <= tolerance;
}

const std::vector<IgnoreRule>& NotReproducible() {
  // Measured: every committed study run twice into two folders (1 and 2 threads) and diffed;
  // these are all the values that differed. No output folder path appears in any output.
  static const std::vector<IgnoreRule> rules = {
      {"report.json", "/provenance",
       "who, when and how the report was made: git_commit, start_time, end_time, wall_time_s, "
       "threads, build, tool, version, seed, study_file (the brief: not compared)"},
      {"report.json", "/result/wall_time_s", "wall time of the run (worst case, design, sizing, boundary)"},
      {"report.json", "/result/campaign/cases_per_second", "throughput of a campaign, wall-clock based"},
      {"report.json", "/result/parts/*/wall_time_s", "wall time of each part of a feasibility study"},
  };
  return rules;
}

const std::vector<std::pair<std::string, std::string>>& SkippedExtensions() {
  static const std::vector<std::pair<std::string, std::string>> skipped = {
      {".html", "report.html embeds the provenance (times, commit); its numbers come from report.json"},
      {".png", "figures: gnuplot's bytes depend on its version and fonts, not on our numbers"},
      {".gp", "figure scripts: text, not numbers; may change with a figure's layout"},
  };
  return skipped;
}

bool PointerMatches(const std::string& pattern, const std::string& pointer) {
  const std::vector<std::string> p = SplitPointer(pattern), s = SplitPointer(pointer);
  if (p.size() > s.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] != "*" && p[i] != s[i]) return false;
  return true;
}

std::vector<Mismatch> CompareJson(const json& committed, const json& regenerated,
                                  const std::vector<std::string>& ignored, const std::string& where) {
  std::vector<Mismatch> out;
  JsonComparer(ignored, where, out).Compare(committed, regenerated, "");
  return out;
}

std::vector<std::string> IgnoredPointersFor(const std::string& file_name) {
  std::vector<std::string> pointers;
  for (const IgnoreRule& rule : NotReproducible())
    if (rule.file == "*" || rule.file == file_name) pointers.push_back(rule.pointer);
  return pointers;
}

std::vector<Mismatch> CompareFiles(const fs::path& committed, const fs::path& regenerated, const std::string& label) {
  const std::string a = ReadFile(committed), b = ReadFile(regenerated);
  switch (KindOf(committed)) {
    case Kind::kJson:
      return CompareJsonText(a, b, label);
    case Kind::kJsonLines:
      return CompareJsonLines(a, b, label);
    case Kind::kCsv:
      return CompareTable(a, b, label, /*csv=*/true);
    case Kind::kDat:
      return CompareTable(a, b, label, /*csv=*/false);
    case Kind::kSkipped:
      return {};
    case Kind::kUnknown:
      break;
  }
  // A file type this tool does not know: exact bytes, so a new output is never ignored silently.
  if (a != b) return {{label, "(" + std::to_string(a.size()) + " bytes)", "(" + std::to_string(b.size()) + " bytes)",
                       "unknown file type, bytes differ"}};
  return {};
}

FolderComparison CompareFolders(const fs::path& committed, const fs::path& regenerated) {
  FolderComparison result;
  if (!fs::is_directory(committed)) {
    result.mismatches.push_back({committed.string(), "(not a folder)", "", "committed folder"});
    return result;
  }
  if (!fs::is_directory(regenerated)) {
    result.mismatches.push_back({regenerated.string(), "", "(not a folder)", "regenerated folder"});
    return result;
  }
  const std::set<std::string> a = FilesUnder(committed), b = FilesUnder(regenerated);
  // Not results, never committed (.gitignore): restart.jsonl is a resume cache in completion
  // order, .tumbledock the output folder's marker and lock (app/output_folder.h). Skipped on both
  // sides: a report regenerated in place (scripts/regenerate-reports.sh) leaves both beside it.
  const auto not_a_result = [](const std::string& file) {
    const std::string name = fs::path(file).filename().string();
    return name == "restart.jsonl" || name == ".tumbledock";
  };
  for (const std::string& file : a) {
    if (not_a_result(file)) continue;
    if (KindOf(file) == Kind::kSkipped) {
      ++result.files_skipped;
      if (!b.count(file)) result.mismatches.push_back({file, "(present)", kAbsent, "file missing in the regenerated folder"});
      continue;
    }
    if (!b.count(file)) {
      result.mismatches.push_back({file, "(present)", kAbsent, "file missing in the regenerated folder"});
      continue;
    }
    ++result.files_compared;
    const std::vector<Mismatch> m = CompareFiles(committed / file, regenerated / file, file);
    result.mismatches.insert(result.mismatches.end(), m.begin(), m.end());
  }
  for (const std::string& file : b) {
    if (not_a_result(file)) continue;
    if (!a.count(file)) result.mismatches.push_back({file, kAbsent, "(present)", "file not in the committed folder"});
  }
  return result;
}

}  // namespace tumbledock::reports
