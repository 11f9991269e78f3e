// tumbledock.Study (study/study.h: the same reader as `tumbledock validate`) and
// tumbledock.StudyError (core/error.h's ConfigError, with every issue's file and JSON pointer).
#include <pybind11/stl.h>

#include "bindings.h"
#include "study/study.h"

namespace tumbledock::python {
namespace {

std::string PathText(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

/// StudyError(message) with .issues [{file, pointer, message}], and .pointer, .file of the first.
void RaiseStudyError(PyObject* type, const ConfigError& e) {
  py::list issues;
  for (const ConfigIssue& i : e.issues()) {
    py::dict d;
    d["file"] = i.file;
    d["pointer"] = i.json_pointer;
    d["message"] = i.message;
    issues.append(d);
  }
  py::object error = py::reinterpret_borrow<py::object>(type)(py::str(e.what()));
  error.attr("issues") = issues;
  error.attr("pointer") = e.issues().empty() ? std::string() : e.issues().front().json_pointer;
  error.attr("file") = e.issues().empty() ? std::string() : e.issues().front().file;
  PyErr_SetObject(type, error.ptr());
}

}  // namespace

void BindStudy(py::module_& m) {
  // A ValueError: bad input, as the CLI's exit code 2. Kept for the process's life (the
  // translator below may run at any time until the interpreter ends).
  static PyObject* const study_error =
      PyErr_NewExceptionWithDoc("_tumbledock.StudyError",
                                "A study (or another input) broke a rule: .issues lists every "
                                "one as {file, pointer, message}; .pointer and .file are the "
                                "first's JSON pointer and file.",
                                PyExc_ValueError, nullptr);
  m.attr("StudyError") = py::handle(study_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      RaiseStudyError(study_error, e);
    }
  });

  py::class_<study::Study>(m, "Study", "A checked study with every default resolved")
      .def_static(
          "load", [](const py::object& path) { return study::LoadStudy(PathText(path)); },
          py::arg("path"), "Reads and checks a study file (raises StudyError)")
      .def_static(
          "from_dict",
          [](const py::object& document, const std::string& file) {
            return study::LoadStudyFromJson(FromPython(document), file);
          },
          py::arg("document"), py::arg("file") = "",
          "Checks a study given as a dict (`file` only names it in messages)")
      .def("resolved", [](const study::Study& s) { return ToPython(s.resolved); },
           "The study with every default filled in, as a dict")
      .def_property_readonly("name", [](const study::Study& s) { return s.name; })
      .def_property_readonly("kind", [](const study::Study& s) { return study::ToString(s.kind); })
      .def_property_readonly("seed", [](const study::Study& s) { return s.seed; })
      .def_property_readonly("description", [](const study::Study& s) { return s.description; })
      .def_property_readonly("file", [](const study::Study& s) { return s.file; })
      .def_property_readonly("warnings", [](const study::Study& s) { return s.warnings; })
      .def("__repr__", [](const study::Study& s) {
        return "<tumbledock.Study " + std::string(study::ToString(s.kind)) + " \"" + s.name + "\">";
      });
}

}  // namespace tumbledock::python
