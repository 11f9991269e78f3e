// tabular/record_columns.h, column_units.h and journal_table.h: a column's type is learnt from
// every row (so a reader of any block size gets the same table), missing cells have their
// documented fill, units follow the names, and streaming in blocks gives the whole table's rows.
#include "tabular/record_columns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tabular/column_units.h"
#include "tabular/journal_table.h"

namespace tumbledock::tabular {
namespace {

using nlohmann::json;

const ColumnSpec& Find(const std::vector<ColumnSpec>& columns, const std::string& name) {
  for (const ColumnSpec& c : columns) {
    if (c.name == name) return c;
  }
  ADD_FAILURE() << "no column " << name;
  static const ColumnSpec none;
  return none;
}

TEST(RecordColumns, TypesAreLearntFromEveryRow) {
  SchemaBuilder b;
  b.Add(json::parse(R"({"index": 0, "steps": 3, "ok": true, "x": 1, "v": [1, 2, 3], "s": "a"})"));
  b.Add(json::parse(R"({"index": 1, "ok": null, "x": 2.5, "v": [4, 5, 6], "s": 7})"));
  const std::vector<ColumnSpec> c = b.Columns();
  EXPECT_EQ(Find(c, "index").type, ColumnType::kInteger);
  EXPECT_EQ(Find(c, "steps").type, ColumnType::kNumber);  // missing in a row: NaN there
  EXPECT_EQ(Find(c, "ok").type, ColumnType::kBoolean);
  EXPECT_EQ(Find(c, "x").type, ColumnType::kNumber);      // an integer and a double
  EXPECT_EQ(Find(c, "v[2]").type, ColumnType::kInteger);
  EXPECT_EQ(Find(c, "s").type, ColumnType::kText);        // a string wins; 7 is written "7"

  RowBlock rows(c);
  rows.Add(json::parse(R"({"index": 0, "steps": 3, "ok": true, "x": 1, "v": [1, 2, 3], "s": "a"})"));
  rows.Add(json::parse(R"({"index": 1, "ok": null, "x": 2.5, "v": [4, 5, 6], "s": 7})"));
  auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].name == name) return rows.Cells(i);
    }
    return ColumnCells{};
  };
  EXPECT_EQ(at("steps").numbers[0], 3.0);
  EXPECT_TRUE(std::isnan(at("steps").numbers[1]));
  EXPECT_EQ(at("ok").booleans, (std::vector<std::int8_t>{1, -1}));
  EXPECT_EQ(at("s").texts, (std::vector<std::string>{"a", "7"}));
  EXPECT_EQ(at("v[1]").integers, (std::vector<std::int64_t>{2, 5}));
}

TEST(RecordColumns, UnitsFollowTheNames) {
  EXPECT_EQ(UnitOf("parameters.debris_spin_deg_s"), "deg/s");
  EXPECT_EQ(UnitOf("metrics.final_speed_m_s"), "m/s");
  EXPECT_EQ(UnitOf("metrics.capture_time_s"), "s");
  EXPECT_EQ(UnitOf("parameters.wheel_momentum_max_Nms"), "N·m·s");
  EXPECT_EQ(UnitOf("metrics.peak_wheel_momentum"), "N·m·s");
  EXPECT_EQ(UnitOf("metrics.diagnosis.peak_demanded_thrust"), "N");
  EXPECT_EQ(UnitOf("parameters.initial_position_offset_m[1]"), "m");
  EXPECT_EQ(UnitOf("metrics.riccati_failures"), "-");
}

TEST(JournalTable, BlocksGiveTheWholeTable) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tabular_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "cases.jsonl").string();
  {
    std::ofstream f(path);
    for (int i = 0; i < 5; ++i) f << json{{"index", i}, {"m", {{"x", i * 0.5}}}}.dump() << "\n";
    f << R"({"index": 5, "m)";  // a torn tail: skipped
  }
  std::vector<long> sizes;
  std::vector<std::int64_t> indices;
  StreamTable(
      path, 2, [](const std::vector<ColumnSpec>& c, long rows) {
        EXPECT_EQ(c.size(), 2u);
        EXPECT_EQ(rows, 5);
      },
      [&](const RowBlock& b) {
        sizes.push_back(b.Rows());
        indices.insert(indices.end(), b.Cells(0).integers.begin(), b.Cells(0).integers.end());
      });
  EXPECT_EQ(sizes, (std::vector<long>{2, 2, 1}));
  EXPECT_EQ(indices, (std::vector<std::int64_t>{0, 1, 2, 3, 4}));
  const Table whole = ReadTable(path);
  EXPECT_EQ(whole.rows, 5);
  EXPECT_EQ(whole.cells[1].numbers, (std::vector<double>{0, 0.5, 1, 1.5, 2}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tumbledock::tabular
