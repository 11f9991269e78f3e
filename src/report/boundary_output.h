#pragma once
/// A boundary run's outputs: report.json's result (boundary_output.cpp) and the figures (gnuplot,
/// boundary_figures.cpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "boundary/boundary_study.h"
#include "report/output_target.h"

namespace tumbledock::report {

/// The `result` object of report.json (schemas/report.schema.json, boundary_result).
nlohmann::json BoundaryResultJson(const boundary::BoundaryJob& job, const boundary::BoundaryRun& run,
                                  const nlohmann::json& files);

/// Writes the figures' data and gnuplot script into `directory` and runs gnuplot: boundary
/// points with the fitted surface (slices; a contour map for two or more coordinates) and the
/// physical bound, and the acceptable area in the (spin, coordinate) plane of each coordinate
/// (paper Fig. 9). Returns the PNGs written; `warning` receives gnuplot's complaint.
std::vector<std::string> PlotBoundary(const std::string& directory, const boundary::BoundaryJob& job,
                                      const boundary::BoundaryRun& run, std::string* warning);

/// Kind boundary: the figures and report.json.
Written WriteOutputs(const OutputTarget& target, const boundary::BoundaryJob& job,
                     const boundary::BoundaryRun& outcome);

}  // namespace tumbledock::report
