// Runs a study into a folder exactly as `tumbledock run` does (app::RunStudy: the same claim of
// the folder, the same Run overloads, the same writers), reads a folder's files and tables, and
// exports its table (tabular/table_export.h). The GIL is released while a run works.
#include <pybind11/stl.h>

#include "app/commands.h"
#include "bindings.h"
#include "core/safe_file.h"
#include "tabular/column_units.h"
#include "tabular/table_export.h"

namespace tumbledock::python {
namespace {

int RunInto(const study::Study& s, const std::string& dir, int threads, const py::object& progress,
            bool resume, bool force, bool quiet) {
  app::RunOptions options;
  options.threads = CheckedThreads(threads);
  options.quiet = quiet;
  options.resume = resume;
  options.force = force;
  if (!progress.is_none()) {
    // The callable is used by pointer: the observer is copied inside the app without the GIL,
    // and a py::object must not be copied (its reference count changed) there.
    const py::object* callback = &progress;
    options.progress = [callback](const engine::ProgressEvent& e) {
      py::gil_scoped_acquire gil;
      py::dict event;
      event["unit"] = e.unit;
      event["done"] = e.done;
      event["total"] = e.total;
      event["not_ok"] = e.not_ok;
      event["detail"] = e.detail;
      event["note"] = e.note;
      (*callback)(event);
    };
  }
  py::gil_scoped_release release;
  return app::RunStudy(s, s.file, dir, options);
}

/// The bytes of DIR/relative, read without following a symbolic link; None when it is absent.
py::object ReadInside(const std::string& dir, const std::string& relative) {
  std::string why;
  const std::optional<std::string> text = ReadFileInside(dir, relative, &why);
  if (!text) {
    if (why == kMissing) return py::none();
    throw ConfigError(dir + "/" + relative, "", "cannot read: " + why);
  }
  return py::bytes(*text);
}

py::object FindTable(const std::string& dir) {
  const std::optional<tabular::JournalTable> t = tabular::FindJournalTable(dir);
  if (!t) return py::none();
  return py::make_tuple(t->path, t->name);
}

py::dict ReadTable(const std::string& path) {
  tabular::Table table;
  {
    py::gil_scoped_release release;
    table = tabular::ReadTable(path);
  }
  return TableToPython(table);
}

py::dict Export(const std::string& dir, const std::string& format, const std::string& out) {
  const tabular::ExportFormat f = tabular::ParseExportFormat(format, "format");
  tabular::ExportResult r;
  {
    py::gil_scoped_release release;
    r = tabular::ExportTable(dir, f, out);
  }
  py::dict d;
  d["path"] = r.path;
  d["table"] = r.table;
  d["rows"] = r.rows;
  d["columns"] = r.columns;
  return d;
}

}  // namespace

void BindRun(py::module_& m) {
  m.def("run_into", &RunInto, py::arg("study"), py::arg("directory"), py::arg("threads"),
        py::arg("progress"), py::arg("resume"), py::arg("force"), py::arg("quiet"),
        "Runs the study into the folder as `tumbledock run --out` does; returns its exit code");
  m.def("read_inside", &ReadInside, py::arg("directory"), py::arg("relative"));
  m.def("find_table", &FindTable, py::arg("directory"),
        "(journal path, 'cases' | 'evaluations') of the folder, or None");
  m.def("read_table", &ReadTable, py::arg("path"), "A journal as columns (tabular/)");
  m.def("export_table", &Export, py::arg("directory"), py::arg("format"), py::arg("out"));
  m.def("unit_of", &tabular::UnitOf, py::arg("column"), "A column name's unit (tabular/column_units.h)");
  m.attr("have_hdf5") = tabular::HaveHdf5();
}

}  // namespace tumbledock::python
