#pragma once
/// A journal of JSON records (cases.jsonl, evaluations.jsonl) seen as one table: each record is
/// one row, each leaf of its object tree one column named by its path ("index",
/// "parameters.debris_spin_deg_s", "parameters.misalignment_direction[0]",
/// "metrics.diagnosis.reason"). A null or absent leaf is a missing cell (an error case has no
/// metrics), so the columns are the union over all records, in the order first seen.
///
/// A column's type is learnt from every value it holds, so that a reader of any row count gets
/// the same table: text if any value is a string, else boolean if every value is a boolean, else
/// integer if every value is an integer and none is missing, else number (missing: NaN). A value
/// that does not fit its column's type (a number in a text column) is written as its JSON text.
/// Arrays of arrays or of objects are kept whole, as JSON text: no journal holds one today.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tumbledock::tabular {

enum class ColumnType { kInteger, kNumber, kBoolean, kText };

/// "integer", "number", "boolean", "text".
const char* ToString(ColumnType type);

struct ColumnSpec {
  std::string name;  ///< the leaf's path, as above
  ColumnType type = ColumnType::kNumber;
  std::string unit;  ///< tabular/column_units.h ("-" dimensionless, "" for text)
};

/// One column's cells of a block of rows; only the vector of its type is used. A missing
/// boolean is −1, a missing number NaN, a missing text "".
struct ColumnCells {
  std::vector<std::int64_t> integers;
  std::vector<double> numbers;
  std::vector<std::int8_t> booleans;
  std::vector<std::string> texts;
};

/// Learns the columns of a table from its records, one at a time (memory: the columns only).
class SchemaBuilder {
 public:
  void Add(const nlohmann::json& record);
  long Rows() const { return rows_; }
  /// The columns in the order first seen, typed as above, each with its unit.
  std::vector<ColumnSpec> Columns() const;

 private:
  struct Seen {
    long values = 0;  ///< rows where it is present and not null
    bool text = false, boolean = false, integer = false, number = false;
  };
  void Visit(const std::string& path, const nlohmann::json& value);
  std::vector<std::string> order_;
  std::map<std::string, Seen> seen_;
  long rows_ = 0;
};

/// A block of rows of a known schema, column by column.
class RowBlock {
 public:
  explicit RowBlock(const std::vector<ColumnSpec>& columns);
  /// Appends the record as one row (a leaf not in the schema is a bug of the caller: throws).
  void Add(const nlohmann::json& record);
  long Rows() const { return rows_; }
  const ColumnCells& Cells(std::size_t column) const { return cells_[column]; }
  void Clear();

 private:
  void Fill(const std::string& path, const nlohmann::json& value, std::vector<bool>* filled);
  void Put(std::size_t column, const nlohmann::json& value);
  void PutMissing(std::size_t column);
  const std::vector<ColumnSpec>& columns_;
  std::map<std::string, std::size_t> index_;
  std::vector<ColumnCells> cells_;
  long rows_ = 0;
};

}  // namespace tumbledock::tabular
