#pragma once
/// Figures drawn by gnuplot (Debian gnuplot-nox, pngcairo terminal): the tool writes a .gp
/// script beside its data and runs it. A missing or failing gnuplot is reported as a warning,
/// never a failed run: the numbers in report.json do not depend on it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tumbledock::report {

/// `text` as a gnuplot string constant that gnuplot takes literally: single-quoted (gnuplot does
/// no backtick command substitution, no `@` macro expansion and no escapes inside single quotes),
/// each `'` shown as ’ (U+2019: gnuplot 5.4 reads a doubled quote inside a string but not at its
/// start, so doubling cannot quote every text), and each control character (NUL, newline, ...)
/// replaced by a space — a newline ends a gnuplot command even inside quotes, and the next line
/// could be `system "…"`. Every text that comes from a study (its name, labels, parameter names)
/// reaches a script only through this (LIBRARIES.md, gnuplot).
std::string GnuplotLiteral(std::string_view text);

/// "set title <GnuplotLiteral(text)> noenhanced\n": a figure title drawn as plain text.
std::string GnuplotTitle(std::string_view text);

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
