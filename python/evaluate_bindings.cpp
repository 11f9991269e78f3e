// tumbledock.evaluate: a batch of parameter points through the evaluation engine
// (analysis::EvaluateCases: the campaign's own case function and records), in parallel with the
// GIL released; the records come back as the same columns as a campaign's cases.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <thread>

#include "analysis/campaign.h"
#include "bindings.h"
#include "scenario/case_parameters.h"
#include "study/study.h"

namespace tumbledock::python {
namespace {

using scenario::CaseParameters;

/// The points as cases 0..n−1: each key a case parameter (scenario/case_parameters.h), each value
/// n numbers (a scalar) or n × 3 (a direction or a vector). ConfigError names the key.
std::vector<CaseParameters> CasesOf(const py::dict& points) {
  if (points.size() == 0) throw ConfigError("points", "", "expected at least one case parameter");
  std::vector<CaseParameters> cases;
  long n = -1;
  for (const auto& [key, value] : points) {
    const std::string name = py::str(key).cast<std::string>();
    const scenario::CaseParameterInfo* info = scenario::FindCaseParameter(name);
    if (info == nullptr) {
      throw ConfigError("points", "/" + name,
                        "not a case parameter; expected one of " + scenario::CaseParameterList());
    }
    const int width = scenario::ValueSize(info->shape);
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    const bool shaped = a && (width == 1 ? a.ndim() == 1 : a.ndim() == 2 && a.shape(1) == width);
    if (!shaped) {
      throw ConfigError("points", "/" + name,
                        width == 1 ? "expected a 1-D array of numbers (one per point)"
                                   : "expected an array of shape (points, 3)");
    }
    const long rows = static_cast<long>(a.shape(0));
    if (n >= 0 && rows != n) {
      throw ConfigError("points", "/" + name,
                        "has " + std::to_string(rows) + " points, the others " + std::to_string(n));
    }
    if (n < 0) {
      n = rows;
      cases.resize(static_cast<std::size_t>(n));
      for (long i = 0; i < n; ++i) cases[static_cast<std::size_t>(i)].index = i;
    }
    const double* data = a.data();
    for (long i = 0; i < n; ++i) {
      std::vector<double> v(data + i * width, data + (i + 1) * width);
      cases[static_cast<std::size_t>(i)].values.push_back({name, std::move(v)});
    }
  }
  return cases;
}

py::dict Evaluate(const study::Study& s, const py::dict& points, std::optional<int> threads) {
  const std::vector<CaseParameters> cases = CasesOf(points);
  int n_threads = CheckedThreads(threads.value_or(0));
  if (n_threads == 0) n_threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tabular::Table table;
  {
    py::gil_scoped_release release;
    const auto run_case = [&s](const CaseParameters& p) {
      return scenario::RunCaseAt(s.simulation, p, s.assumed_misalignment_follows_true);
    };
    const std::vector<analysis::CaseRecord> records =
        analysis::EvaluateCases(cases, run_case, n_threads);
    std::vector<std::string> lines;
    lines.reserve(records.size());
    for (const analysis::CaseRecord& r : records) lines.push_back(r.line);
    table = tabular::TableOfLines(lines);
  }
  return TableToPython(table);
}

}  // namespace

void BindEvaluate(py::module_& m) {
  m.def("evaluate", &Evaluate, py::arg("study"), py::arg("points"), py::arg("threads") = py::none(),
        "Runs the study's simulation at each point (dict of arrays keyed by case parameter) on "
        "the engine's threads; returns the records' columns (as a campaign's cases)");
}

}  // namespace tumbledock::python
