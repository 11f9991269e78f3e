#include "tabular/journal_table.h"

#include <cerrno>
#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "core/safe_file.h"

namespace tumbledock::tabular {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Calls line(text, has_newline, number) for each line of the regular file `path`, streamed
/// (core/safe_file.h), the last one without its newline too.
void ForEachLine(const std::string& path,
                 const std::function<void(const std::string&, bool, long)>& line) {
  long number = 0;
  std::string tail;
  const std::optional<off_t> size = ForEachLineOfRegularFile(
      path,
      [&](const std::string& text, off_t) {
        line(text, true, ++number);
        return true;
      },
      &tail);
  if (!size) throw std::runtime_error(FileError("cannot open", path, ENOENT));
  if (!tail.empty()) line(tail, false, ++number);
}

}  // namespace

std::optional<JournalTable> FindJournalTable(const std::string& dir) {
  for (const auto& [file, name] : {std::pair{kCasesJournal, "cases"},
                                   std::pair{kEvaluationsJournal, "evaluations"}}) {
    const fs::path p = fs::path(dir) / file;
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec))) return JournalTable{p.string(), name};
  }
  return std::nullopt;
}

JournalTable RequireJournalTable(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError(dir, "", "expected a tumbledock output folder (a run's --out DIR), found " +
                                   std::string(fs::exists(dir, ec) ? "a file" : "nothing"));
  }
  if (std::optional<JournalTable> t = FindJournalTable(dir)) return *t;
  std::string parts;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_directory(ec) && !e.is_symlink(ec) && FindJournalTable(e.path().string())) {
      parts += (parts.empty() ? "" : ", ") + e.path().string();
    }
  }
  throw ConfigError(dir, "",
                    std::string("the folder has no table to export: expected ") + kCasesJournal +
                        " (montecarlo, sweep) or " + kEvaluationsJournal +
                        " (worstcase, design, sizing)" +
                        (parts.empty() ? "" : "; its parts with one: " + parts));
}

void ForEachRecord(const std::string& path,
                   const std::function<void(const json& record, long line)>& record) {
  ForEachLine(path, [&](const std::string& text, bool has_newline, long number) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) return;
    json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object()) {
      if (!has_newline) return;  // a torn last line: the run was killed while writing it
      throw ConfigError(path, "", "line " + std::to_string(number) +
                                      " is not a JSON record (one object per line expected)");
    }
    record(j, number);
  });
}

void StreamTable(const std::string& path, long block_rows,
                 const std::function<void(const std::vector<ColumnSpec>&, long rows)>& schema,
                 const std::function<void(const RowBlock&)>& block) {
  SchemaBuilder builder;
  ForEachRecord(path, [&](const json& r, long) { builder.Add(r); });
  const std::vector<ColumnSpec> columns = builder.Columns();
  schema(columns, builder.Rows());
  RowBlock rows(columns);
  long seen = 0;
  ForEachRecord(path, [&](const json& r, long line) {
    // The journal grew between the passes (a run still writing): the first pass's rows only.
    if (seen == builder.Rows()) return;
    try {
      rows.Add(r);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path, "", "line " + std::to_string(line) + ": " + e.what());
    }
    ++seen;
    if (rows.Rows() == block_rows) {
      block(rows);
      rows.Clear();
    }
  });
  if (rows.Rows() > 0) block(rows);
}

namespace {

/// Appends a block's cells to the whole table's.
void Append(const RowBlock& block, Table* table) {
  for (std::size_t c = 0; c < table->columns.size(); ++c) {
    const ColumnCells& from = block.Cells(c);
    ColumnCells& to = table->cells[c];
    to.integers.insert(to.integers.end(), from.integers.begin(), from.integers.end());
    to.numbers.insert(to.numbers.end(), from.numbers.begin(), from.numbers.end());
    to.booleans.insert(to.booleans.end(), from.booleans.begin(), from.booleans.end());
    to.texts.insert(to.texts.end(), from.texts.begin(), from.texts.end());
  }
  table->rows += block.Rows();
}

}  // namespace

Table ReadTable(const std::string& path) {
  Table table;
  StreamTable(
      path, 65536,
      [&](const std::vector<ColumnSpec>& columns, long) {
        table.columns = columns;
        table.cells.resize(columns.size());
      },
      [&](const RowBlock& block) { Append(block, &table); });
  return table;
}

Table TableOfLines(const std::vector<std::string>& lines) {
  std::vector<json> records;
  records.reserve(lines.size());
  SchemaBuilder builder;
  for (const std::string& l : lines) {
    records.push_back(json::parse(l));
    builder.Add(records.back());
  }
  Table table;
  table.columns = builder.Columns();
  table.cells.resize(table.columns.size());
  RowBlock block(table.columns);
  for (const json& r : records) block.Add(r);
  Append(block, &table);
  return table;
}

}  // namespace tumbledock::tabular
