#pragma once
/// The table of an output folder: every campaign case (DIR/cases.jsonl) or every search
/// evaluation (DIR/evaluations.jsonl), read line by line so that a campaign of 10⁶ cases is
/// streamed in blocks of rows (memory: one block), in two passes over the file: the columns
/// first (a column's type needs every row: tabular/record_columns.h), then the rows. Files are
/// opened without following a symbolic link (core/safe_file.h).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tabular/record_columns.h"

namespace tumbledock::tabular {

inline constexpr const char kCasesJournal[] = "cases.jsonl";
inline constexpr const char kEvaluationsJournal[] = "evaluations.jsonl";

struct JournalTable {
  std::string path;  ///< DIR/cases.jsonl or DIR/evaluations.jsonl
  std::string name;  ///< "cases" or "evaluations": the HDF5 group and the default file name
};

/// The folder's journal: cases.jsonl, else evaluations.jsonl; nullopt when it has neither.
std::optional<JournalTable> FindJournalTable(const std::string& dir);
/// The same, or a ConfigError (exit 2) naming the folder, what was expected and, for a folder
/// whose parts are sub-folders (a feasibility study), the sub-folders that have a journal.
JournalTable RequireJournalTable(const std::string& dir);

/// Calls `record` for each line of the journal, parsed, with its 1-based line number. A line that
/// is not a JSON object throws ConfigError naming the file and line, except a last line without
/// its newline (a torn tail of a killed run, which resume drops too): it is skipped. Blank lines
/// are skipped.
void ForEachRecord(const std::string& path,
                   const std::function<void(const nlohmann::json& record, long line)>& record);

/// Streams the journal as a table: `schema` once with the columns, then `block` for each block
/// of at most `block_rows` rows (in file order).
void StreamTable(const std::string& path, long block_rows,
                 const std::function<void(const std::vector<ColumnSpec>&, long rows)>& schema,
                 const std::function<void(const RowBlock&)>& block);

/// A whole table in memory (the Python module's results).
struct Table {
  std::vector<ColumnSpec> columns;
  std::vector<ColumnCells> cells;  ///< one per column, each Rows() long
  long rows = 0;
};
/// The journal's table.
Table ReadTable(const std::string& path);
/// The table of records given as JSON lines (records of one run in memory).
Table TableOfLines(const std::vector<std::string>& lines);

}  // namespace tumbledock::tabular
