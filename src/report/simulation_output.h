#pragma once
/// Outputs of one simulation: the result object of report.json, trajectory.csv with MODEL.md's
/// column names (SI units, radians), and the gnuplot figures of the paper's Figs. 2–8.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/actuators.h"
#include "report/output_target.h"
#include "scenario/simulation_run.h"
#include "sim/simulation.h"
#include "study/study_job.h"

namespace tumbledock::report {

/// MODEL.md trajectory columns, in order.
const std::vector<std::string>& TrajectoryColumns();

/// Writes the samples as CSV (header row first; full double precision), atomically.
void WriteTrajectoryCsv(const std::string& path, const std::vector<sim::TrajectorySample>& samples);

/// The `result` object of a simulation report; `files` lists what was written beside it.
nlohmann::json SimulationResultJson(const sim::RunMetrics& metrics,
                                    const dynamics::ActuatorLimits& limits,
                                    const nlohmann::json& files);

/// Kind simulation: trajectory.csv, the figures and report.json. `extra` (an object, or null) is
/// merged into the result (a rerun campaign case adds its record).
Written WriteOutputs(const OutputTarget& target, const study::SimulationJob& job,
                     const scenario::SimulationRun& outcome,
                     const nlohmann::json& extra = nullptr);

}  // namespace tumbledock::report
