#pragma once
// The pieces of the tumbledock Python module (_tumbledock), each bound in its own file; the
// module is thin: every call goes to the library the CLI uses (study/, app/, analysis/, tabular/).
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "tabular/journal_table.h"

namespace tumbledock::python {

namespace py = pybind11;

/// JSON ↔ Python through Python's own json module (exact for every JSON value we write).
py::object ToPython(const nlohmann::json& value);
nlohmann::json FromPython(const py::handle& value);

/// A table as {"columns": {name: numpy array}, "units": {name: unit}, "types": {name: type},
/// "rows": n}: numbers float64, integers int64, booleans int8 (1, 0, −1 missing), text object
/// arrays of str (tabular/record_columns.h).
py::dict TableToPython(const tabular::Table& table);

/// `threads` of run and evaluate: 0..kMaxThreads (0: all cores, as the CLI's --threads), else a
/// ConfigError (StudyError) saying so — never a silent default.
int CheckedThreads(int threads);

void BindStudy(py::module_& m);     // Study, StudyError
void BindRun(py::module_& m);       // run, read files, export
void BindEvaluate(py::module_& m);  // evaluate

}  // namespace tumbledock::python
