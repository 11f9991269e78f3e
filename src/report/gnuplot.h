#pragma once
/// Figures drawn by gnuplot (Debian gnuplot-nox, pngcairo terminal): the tool writes a .gp
/// script beside its data and runs it. A missing or failing gnuplot is reported as a warning,
/// never a failed run: the numbers in report.json do not depend on it.
#include <optional>
#include <string>
#include <vector>

namespace tumbledock::report {

/// Runs `gnuplot script` in `directory`; returns "" on success, else what went wrong.
std::string RunGnuplot(const std::string& directory, const std::string& script_name);

/// Figures of one docking run from DIR/trajectory.csv (paper Figs. 2–8): relative trajectory,
/// relative quaternion, relative rate, wheel momentum (with H_max), wheel torque, thrust,
/// docking-point position and velocity. Returns the PNG file names written; `warning` receives
/// gnuplot's complaint, if any.
std::vector<std::string> PlotSimulation(const std::string& directory, const std::string& title,
                                        std::optional<double> wheel_momentum_limit,
                                        std::string* warning);

}  // namespace tumbledock::report
