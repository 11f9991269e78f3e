#include <charconv>
#include <cmath>
#include <system_error>

#include "core/safe_file.h"
#include "tabular/table_writers.h"

namespace tumbledock::tabular {
namespace {

/// RFC 4180: quoted when it holds a separator, a quote or a line break; quotes doubled.
void AppendField(const std::string& text, std::string* out) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    *out += text;
    return;
  }
  *out += '"';
  for (char c : text) {
    if (c == '"') *out += '"';
    *out += c;
  }
  *out += '"';
}

/// The shortest text that reads back to the same double (std::to_chars); NaN: empty.
void AppendNumber(double x, std::string* out) {
  if (std::isnan(x)) return;
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out->append(buffer, r.ptr);
}

class CsvWriter : public TableWriter {
 public:
  CsvWriter(int fd, std::string path, const std::vector<ColumnSpec>& columns)
      : fd_(fd), path_(std::move(path)), columns_(columns) {
    std::string header;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (c > 0) header += ',';
      AppendField(columns_[c].name, &header);
    }
    header += '\n';
    WriteAll(fd_, header, path_);
  }

  void Append(const RowBlock& block) override {
    std::string text;
    for (long r = 0; r < block.Rows(); ++r) {
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        if (c > 0) text += ',';
        const ColumnCells& cells = block.Cells(c);
        switch (columns_[c].type) {
          case ColumnType::kInteger: text += std::to_string(cells.integers[r]); break;
          case ColumnType::kNumber: AppendNumber(cells.numbers[r], &text); break;
          case ColumnType::kBoolean:
            if (cells.booleans[r] >= 0) text += cells.booleans[r] ? "true" : "false";
            break;
          case ColumnType::kText: AppendField(cells.texts[r], &text); break;
        }
      }
      text += '\n';
    }
    WriteAll(fd_, text, path_);
  }

  void Close() override {}  // the exporter's TemporaryFile syncs and renames the descriptor

 private:
  int fd_;
  std::string path_;
  const std::vector<ColumnSpec> columns_;  // a copy: the writer outlives the reader's schema
};

}  // namespace

std::unique_ptr<TableWriter> MakeCsvWriter(int fd, const std::string& path,
                                           const std::vector<ColumnSpec>& columns) {
  return std::make_unique<CsvWriter>(fd, path, columns);
}

}  // namespace tumbledock::tabular
