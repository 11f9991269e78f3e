#include "report/simulation_output.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "analysis/diagnosis_json.h"
#include "analysis/json_values.h"
#include "core/atomic_file.h"
#include "core/constants.h"
#include "report/controller_weights_output.h"
#include "report/gnuplot.h"

namespace tumbledock::report {
namespace {

nlohmann::json ToJson(const Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

void Append(std::string* line, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  if (!line->empty()) *line += ',';
  *line += buffer;
}

template <int N>
void AppendAll(std::string* line, const Eigen::Matrix<double, N, 1>& v) {
  for (int i = 0; i < N; ++i) Append(line, v(i));
}

}  // namespace

const std::vector<std::string>& TrajectoryColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"t"};
    auto add = [&c](const std::string& stem, const std::vector<std::string>& suffixes) {
      for (const std::string& s : suffixes) c.push_back(stem + "_" + s);
    };
    const std::vector<std::string> q{"1", "2", "3", "4"}, xyz{"x", "y", "z"};
    add("q_CD", q);
    add("w_CD_D", xyz);
    add("q_DI", q);
    add("w_DI_D", xyz);
    add("q_CI", q);
    add("w_CI_C", xyz);
    add("r_CD_O", xyz);
    add("v_CD_O", xyz);
    add("r_pts_O", xyz);
    add("v_pts_O", xyz);
    add("h_w_C", xyz);
    add("tau_w_C", xyz);
    add("F_C", xyz);
    return c;
  }();
  return columns;
}

void WriteTrajectoryCsv(const std::string& path, const std::vector<sim::TrajectorySample>& samples) {
  std::string text;
  for (const std::string& c : TrajectoryColumns()) text += (text.empty() ? "" : ",") + c;
  text += '\n';
  for (const sim::TrajectorySample& s : samples) {
    std::string line;
    Append(&line, s.t);
    AppendAll(&line, s.q_CD);
    AppendAll(&line, s.w_CD_D);
    AppendAll(&line, s.state.q_DI);
    AppendAll(&line, s.state.w_DI_D);
    AppendAll(&line, s.state.q_CI);
    AppendAll(&line, s.state.w_CI_C);
    AppendAll(&line, s.state.r_CD_O);
    AppendAll(&line, s.state.v_CD_O);
    AppendAll(&line, s.points.r_pts_O);
    AppendAll(&line, s.points.v_pts_O);
    AppendAll(&line, s.state.h_w_C);
    AppendAll(&line, s.command.tau_w_C);
    AppendAll(&line, s.command.F_C);
    text += line + '\n';
  }
  WriteFileAtomically(path, text);
}

nlohmann::json SimulationResultJson(const sim::RunMetrics& m, const dynamics::ActuatorLimits& limits,
                                    const nlohmann::json& files) {
  using nlohmann::json;
  return json{
      {"status", sim::ToString(m.status)},
      {"message", m.message},
      {"captured", m.captured},
      {"capture_time_s", m.captured ? json(m.capture_time) : json(nullptr)},
      {"end_time_s", m.end_time},
      {"peak_wheel_momentum", m.peak_wheel_momentum},
      {"peak_wheel_momentum_per_wheel", m.peak_wheel_momentum_per_wheel},
      {"peak_wheel_momentum_axes", ToJson(m.peak_wheel_momentum_axes)},
      {"saturated", m.saturated},
      {"saturation_time_s", m.saturated ? json(m.saturation_time) : json(nullptr)},
      {"wheel_momentum_limit", analysis::ValueOrNull(limits.wheel_momentum)},
      {"delta_v", m.delta_v},
      {"peak_wheel_torque", m.peak_wheel_torque},
      {"peak_thrust", m.peak_thrust},
      {"final_errors",
       {{"distance_m", m.final_distance},
        {"speed_m_s", m.final_speed},
        {"attitude_deg", m.final_attitude_error * kRadToDeg},
        {"rate_deg_s", m.final_rate_error * kRadToDeg}}},
      {"final_wheel_momentum_C", ToJson(m.final_wheel_momentum_C)},
      {"riccati",
       {{"failures", m.riccati_failures},
        {"fallbacks", m.riccati_fallbacks},
        {"warm_start_rejections", m.riccati_warm_start_rejections},
        {"max_relative_residual", m.max_riccati_residual}}},
      {"control_steps", m.control_steps},
      {"diagnosis", analysis::DiagnosisJson(m.diagnosis)},
      {"units",
       {{"peak_wheel_momentum", "N·m·s"},
        {"peak_wheel_momentum_per_wheel", "N·m·s"},
        {"delta_v", "m/s"},
        {"peak_wheel_torque", "N·m"},
        {"peak_thrust", "N"},
        {"capture_time_s", "s"}}},
      {"files", files},
  };
}

Written WriteOutputs(const OutputTarget& target, const study::SimulationJob& job,
                     const scenario::SimulationRun& outcome, const nlohmann::json& extra) {
  namespace fs = std::filesystem;
  const std::string& dir = target.directory;
  WriteTrajectoryCsv((fs::path(dir) / "trajectory.csv").string(), outcome.samples);
  nlohmann::json files{{"trajectory", "trajectory.csv"}};
  Written out;
  const std::vector<std::string> figures = PlotSimulation(
      dir, target.title, job.simulation.plant.limits.wheel_momentum, &out.warning);
  for (const std::string& f : figures) files[fs::path(f).stem().string()] = f;
  out.result = SimulationResultJson(outcome.metrics, job.simulation.plant.limits, files);
  out.result["controller_weights"] = ControllerWeightsJson(job.simulation.control);
  if (extra.is_object()) out.result.update(extra);
  WriteReport(target, out.result);
  return out;
}

}  // namespace tumbledock::report
