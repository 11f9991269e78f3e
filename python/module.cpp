// _tumbledock: the compiled half of the `tumbledock` Python package (python/tumbledock/).
#include "bindings.h"

PYBIND11_MODULE(_tumbledock, m) {
  m.doc() = "tumbledock's library: studies, runs, evaluation batches, columnar results";
  tumbledock::python::BindStudy(m);
  tumbledock::python::BindRun(m);
  tumbledock::python::BindEvaluate(m);
}
