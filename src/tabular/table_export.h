#pragma once
/// `tumbledock export DIR --format hdf5|csv`: the folder's table (tabular/journal_table.h: every
/// campaign case or search evaluation, parameters and metrics) as one columnar file an analyst's
/// tools read (h5py, pandas, MATLAB h5read; any CSV reader), streamed in blocks of rows so that
/// 10⁶ cases take the memory of one block. The file is written under a temporary name and
/// renamed onto its final one (core/safe_file.h): a reader never sees half a file and an entry
/// already there (a planted symbolic link too) is replaced, never written through.
///
/// HDF5 layout (docs/python.md): group /<table> ("cases" or "evaluations") with one 1-D,
/// chunked, extendible, deflate-compressed dataset per column, named by the column's path
/// ("metrics.peak_wheel_momentum"); each dataset has the attributes `units` ("N·m·s"; "-"
/// dimensionless; "" text) and `type` (tabular/record_columns.h); integers are int64, numbers
/// float64 (missing: NaN), booleans int8 (1, 0; missing −1), text variable-length UTF-8 (missing:
/// ""). The group's attributes: `columns` (the names in table order), `rows`, `source` (the
/// journal's file name).
///
/// CSV: RFC 4180 (a field with a comma, quote, CR or LF is quoted, quotes doubled), one header
/// line of the column names, numbers as the shortest text that reads back to the same double,
/// booleans true/false, missing cells empty.
#include <string>

namespace tumbledock::tabular {

enum class ExportFormat { kHdf5, kCsv };

/// "hdf5" or "csv" → the format; anything else a ConfigError (exit 2) naming `what`.
ExportFormat ParseExportFormat(const std::string& text, const std::string& what);
/// Whether this build can write HDF5 (libhdf5-dev was found: -DTUMBLEDOCK_HDF5).
bool HaveHdf5();

struct ExportResult {
  std::string path;    ///< the file written
  std::string table;   ///< "cases" or "evaluations"
  long rows = 0;
  long columns = 0;
};

/// Writes the table of the output folder `dir` to `out` ("" → DIR/<table>.h5 or .csv).
/// ConfigError (exit 2) for a folder without a table, a bad journal line, or HDF5 asked of a
/// build without it; std::runtime_error naming the file when writing fails.
ExportResult ExportTable(const std::string& dir, ExportFormat format, const std::string& out);

/// Rows per block: 16384 rows × ~50 columns ≈ 6 MiB of cells, and HDF5's chunk length.
inline constexpr long kExportBlockRows = 16384;

}  // namespace tumbledock::tabular
