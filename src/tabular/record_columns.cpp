#include "tabular/record_columns.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tabular/column_units.h"

namespace tumbledock::tabular {
namespace {

using nlohmann::json;

bool IsScalar(const json& v) { return v.is_primitive(); }  // null, bool, number, string

/// An array is split into path[i] columns only when it is flat (a vector of numbers); anything
/// deeper is one JSON text cell (see the header).
bool IsFlatArray(const json& v) {
  if (!v.is_array()) return false;
  for (const json& e : v) {
    if (!IsScalar(e)) return false;
  }
  return true;
}

/// Calls leaf(path, value) for every leaf of `record` (objects by key in the record's own order,
/// nlohmann's sorted order, so every record visits the same names in the same order).
template <class Leaf>
void ForEachLeaf(const std::string& path, const json& value, const Leaf& leaf) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) {
      ForEachLeaf(path.empty() ? key : path + "." + key, child, leaf);
    }
  } else if (IsFlatArray(value)) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      leaf(path + "[" + std::to_string(i) + "]", value[i]);
    }
  } else {
    leaf(path, value);  // a scalar, or an array kept whole as text
  }
}

}  // namespace

const char* ToString(ColumnType type) {
  switch (type) {
    case ColumnType::kInteger: return "integer";
    case ColumnType::kNumber: return "number";
    case ColumnType::kBoolean: return "boolean";
    case ColumnType::kText: return "text";
  }
  return "number";
}

void SchemaBuilder::Add(const json& record) {
  if (!record.is_object()) throw std::invalid_argument("a table row must be a JSON object");
  ForEachLeaf("", record, [this](const std::string& path, const json& v) { Visit(path, v); });
  ++rows_;
}

void SchemaBuilder::Visit(const std::string& path, const json& value) {
  auto [it, inserted] = seen_.try_emplace(path);
  if (inserted) order_.push_back(path);
  Seen& s = it->second;
  if (value.is_null()) return;
  ++s.values;
  if (value.is_string() || value.is_array()) {
    s.text = true;
  } else if (value.is_boolean()) {
    s.boolean = true;
  } else if (value.is_number_integer()) {
    s.integer = true;
  } else {
    s.number = true;
  }
}

std::vector<ColumnSpec> SchemaBuilder::Columns() const {
  std::vector<ColumnSpec> columns;
  for (const std::string& name : order_) {
    const Seen& s = seen_.at(name);
    ColumnSpec c;
    c.name = name;
    if (s.text) {
      c.type = ColumnType::kText;
    } else if (s.boolean && !s.integer && !s.number) {
      c.type = ColumnType::kBoolean;
    } else if (s.integer && !s.number && !s.boolean && s.values == rows_) {
      c.type = ColumnType::kInteger;
    } else {
      c.type = ColumnType::kNumber;  // also a column never holding a value: all NaN
    }
    c.unit = c.type == ColumnType::kText ? "" : UnitOf(name);
    columns.push_back(std::move(c));
  }
  return columns;
}

RowBlock::RowBlock(const std::vector<ColumnSpec>& columns)
    : columns_(columns), cells_(columns.size()) {
  for (std::size_t i = 0; i < columns.size(); ++i) index_[columns[i].name] = i;
}

void RowBlock::Clear() {
  for (ColumnCells& c : cells_) c = ColumnCells{};
  rows_ = 0;
}

void RowBlock::Add(const json& record) {
  if (!record.is_object()) throw std::invalid_argument("a table row must be a JSON object");
  std::vector<bool> filled(columns_.size(), false);
  ForEachLeaf("", record,
              [&](const std::string& path, const json& v) { Fill(path, v, &filled); });
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (!filled[i]) PutMissing(i);
  }
  ++rows_;
}

void RowBlock::Fill(const std::string& path, const json& value, std::vector<bool>* filled) {
  const auto it = index_.find(path);
  if (it == index_.end()) {
    throw std::invalid_argument("the record has a field " + path +
                                " its table's columns do not have (the file changed while read?)");
  }
  (*filled)[it->second] = true;
  if (value.is_null()) {
    PutMissing(it->second);
  } else {
    Put(it->second, value);
  }
}

void RowBlock::Put(std::size_t column, const json& v) {
  ColumnCells& c = cells_[column];
  switch (columns_[column].type) {
    case ColumnType::kText:
      c.texts.push_back(v.is_string() ? v.get<std::string>() : v.dump());
      break;
    case ColumnType::kBoolean:
      c.booleans.push_back(v.get<bool>() ? 1 : 0);
      break;
    case ColumnType::kInteger:
      c.integers.push_back(v.get<std::int64_t>());
      break;
    case ColumnType::kNumber:
      c.numbers.push_back(v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>());
      break;
  }
}

void RowBlock::PutMissing(std::size_t column) {
  ColumnCells& c = cells_[column];
  switch (columns_[column].type) {
    case ColumnType::kText: c.texts.emplace_back(); break;
    case ColumnType::kBoolean: c.booleans.push_back(-1); break;
    // Learnt as integer only when no row misses it (SchemaBuilder::Columns): a bug otherwise.
    case ColumnType::kInteger:
      throw std::logic_error("integer column " + columns_[column].name + " has a missing cell");
    case ColumnType::kNumber: c.numbers.push_back(std::numeric_limits<double>::quiet_NaN()); break;
  }
}

}  // namespace tumbledock::tabular
