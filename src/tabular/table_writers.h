#pragma once
/// The two writers of tabular/table_export.h, each streaming blocks of rows into a file it was
/// handed (a temporary file the exporter renames once the writer is closed).
#include <memory>
#include <string>
#include <vector>

#include "tabular/record_columns.h"

namespace tumbledock::tabular {

class TableWriter {
 public:
  virtual ~TableWriter() = default;
  virtual void Append(const RowBlock& block) = 0;
  /// Flushes and closes the file; a failure throws (the file must then not be committed).
  virtual void Close() = 0;
};

/// RFC 4180 CSV into the open descriptor `fd` (owned by the caller), `path` in messages.
std::unique_ptr<TableWriter> MakeCsvWriter(int fd, const std::string& path,
                                           const std::vector<ColumnSpec>& columns);
/// HDF5 file at `path` (created afresh, truncating the caller's empty temporary file), group
/// `group`; `source` is the journal's name for the group's attribute. Throws when HDF5 is absent.
std::unique_ptr<TableWriter> MakeHdf5Writer(const std::string& path, const std::string& group,
                                            const std::string& source,
                                            const std::vector<ColumnSpec>& columns, long rows);

}  // namespace tumbledock::tabular
