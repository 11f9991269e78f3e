#include "tabular/table_export.h"

#include <filesystem>

#include "core/error.h"
#include "core/safe_file.h"
#include "tabular/journal_table.h"
#include "tabular/table_writers.h"

namespace tumbledock::tabular {

namespace fs = std::filesystem;

ExportFormat ParseExportFormat(const std::string& text, const std::string& what) {
  if (text == "hdf5") return ExportFormat::kHdf5;
  if (text == "csv") return ExportFormat::kCsv;
  throw ConfigError(what, "", "expected an export format hdf5 or csv, got \"" + text + "\"");
}

bool HaveHdf5() {
#ifdef TUMBLEDOCK_HAVE_HDF5
  return true;
#else
  return false;
#endif
}

ExportResult ExportTable(const std::string& dir, ExportFormat format, const std::string& out) {
  const JournalTable journal = RequireJournalTable(dir);
  ExportResult result;
  result.table = journal.name;
  result.path = !out.empty() ? out
                             : (fs::path(dir) / (journal.name + (format == ExportFormat::kHdf5
                                                                      ? ".h5" : ".csv"))).string();
  if (format == ExportFormat::kHdf5 && !HaveHdf5()) {
    MakeHdf5Writer(result.path, "", "", {}, 0);  // throws the explanation
  }
  // Written under a temporary name beside the final one, renamed once complete.
  TemporaryFile file(result.path);
  std::unique_ptr<TableWriter> writer;
  StreamTable(
      journal.path, kExportBlockRows,
      [&](const std::vector<ColumnSpec>& columns, long rows) {
        result.rows = rows;
        result.columns = static_cast<long>(columns.size());
        writer = format == ExportFormat::kHdf5
                     ? MakeHdf5Writer(file.path(), journal.name,
                                      fs::path(journal.path).filename().string(), columns, rows)
                     : MakeCsvWriter(file.fd(), file.path(), columns);
      },
      [&](const RowBlock& block) { writer->Append(block); });
  writer->Close();
  file.Commit();
  return result;
}

}  // namespace tumbledock::tabular
