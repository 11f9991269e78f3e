// Values crossing between Python and the library: JSON documents, tables, thread counts.
#include <pybind11/numpy.h>

#include "bindings.h"
#include "core/error.h"
#include "core/input_limits.h"

namespace tumbledock::python {

int CheckedThreads(int threads) {
  if (threads < 0 || threads > kMaxThreads) {
    throw ConfigError("threads", "", "expected 0.." + std::to_string(kMaxThreads) +
                                         " worker threads (0: all cores), got " +
                                         std::to_string(threads));
  }
  return threads;
}

py::object ToPython(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

nlohmann::json FromPython(const py::handle& value) {
  // allow_nan=False: NaN and inf are not JSON, the study reader would never see them.
  // numpy scalars and arrays (a study built from computed values) become plain numbers and lists.
  const py::cpp_function plain([](const py::object& o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("a study holds only JSON values (dict, list, str, number, bool, None), "
                         "got " + py::repr(o).cast<std::string>());
  });
  const std::string text = py::module_::import("json")
                               .attr("dumps")(value, py::arg("allow_nan") = false,
                                              py::arg("default") = plain)
                               .cast<std::string>();
  return nlohmann::json::parse(text);
}

namespace {

template <class T>
py::array_t<T> Array(const std::vector<T>& values) {
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array TextArray(const std::vector<std::string>& values) {
  py::list items;
  for (const std::string& v : values) items.append(py::str(v));
  return py::module_::import("numpy").attr("array")(items, py::arg("dtype") = "object");
}

}  // namespace

py::dict TableToPython(const tabular::Table& table) {
  py::dict columns, units, types;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const tabular::ColumnSpec& spec = table.columns[c];
    const tabular::ColumnCells& cells = table.cells[c];
    py::object array;
    switch (spec.type) {
      case tabular::ColumnType::kInteger: array = Array(cells.integers); break;
      case tabular::ColumnType::kNumber: array = Array(cells.numbers); break;
      case tabular::ColumnType::kBoolean: array = Array(cells.booleans); break;
      case tabular::ColumnType::kText: array = TextArray(cells.texts); break;
    }
    columns[py::str(spec.name)] = array;
    units[py::str(spec.name)] = spec.unit;
    types[py::str(spec.name)] = tabular::ToString(spec.type);
  }
  py::dict out;
  out["columns"] = columns;
  out["units"] = units;
  out["types"] = types;
  out["rows"] = table.rows;
  return out;
}

}  // namespace tumbledock::python
