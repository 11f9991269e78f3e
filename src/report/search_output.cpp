#include "report/search_output.h"

#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "core/constants.h"
#include "report/controller_weights_output.h"
#include "report/gnuplot.h"

namespace tumbledock::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<json> HistoryLines(const search::OptimiseResult& r) {
  std::vector<json> lines;
  for (const search::Evaluation& e : r.history) lines.push_back(e.ToJson());
  for (const search::Evaluation& e : r.random) lines.push_back(e.ToJson());
  return lines;
}

void WriteLines(const std::string& dir, const std::vector<json>& lines) {
  std::string text;
  for (const json& l : lines) text += l.dump() + "\n";
  WriteFileAtomically((fs::path(dir) / kEvaluationsFile).string(), text);
}

json WorstJson(const search::WorstCaseResult& w) {
  json j = w.worst.ToJson();
  j["x"] = w.x;
  j["peak_wheel_momentum"] = w.peak_demanded_wheel_momentum;
  return j;
}

long RunawayCount(const std::vector<search::Evaluation>& history) {
  long n = 0;
  for (const search::Evaluation& e : history) n += e.detail.value("runaway", false) ? 1 : 0;
  return n;
}

json RandomJson(const search::WorstCaseResult& w) {
  if (!w.random_worst) return nullptr;
  const double search = w.peak_demanded_wheel_momentum;
  const double random = w.random_worst->peak_demanded_wheel_momentum;
  json j = w.random_worst->ToJson();
  j["evaluations"] = w.search.random.size();
  j["peak_wheel_momentum"] = random;
  j["search_minus_random"] = search - random;
  j["search_over_random"] = random > 0 ? json(search / random) : json(nullptr);
  // The objective both maximised: the peak demand, or for runaway points (both at the cap)
  // cap·(2 − t_cap/T), so the sooner one ran away scores higher (search/worst_case.h).
  j["objective"] = w.search.random_best_value;
  j["search_objective"] = w.search.value;
  j["search_objective_minus_random"] = w.search.value - w.search.random_best_value;
  return j;
}

/// best_so_far.dat / .png: the search's best-so-far against random sampling's.
std::string PlotBestSoFar(const std::string& dir, const std::string& title,
                          const search::OptimiseResult& r, std::optional<double> H_max,
                          std::string* warning) {
  const std::vector<double> search_best = search::BestSoFar(r.history, true);
  const std::vector<double> random_best = search::BestSoFar(r.random, true);
  std::ostringstream dat;
  dat << "# evaluation search_best_Nms random_best_Nms\n";
  for (std::size_t i = 0; i < search_best.size(); ++i) {
    dat << i + 1 << " " << search_best[i] << " "
        << (i < random_best.size() ? std::to_string(random_best[i]) : std::string("NaN")) << "\n";
  }
  WriteFileAtomically((fs::path(dir) / "best_so_far.dat").string(), dat.str());
  std::ostringstream gp;
  gp << GnuplotPreamble("the search against random sampling")
     << "set key bottom right\nset output 'best_so_far.png'\n"
     << GnuplotTitle(title + ": worst case found so far")
     << "set xlabel 'evaluations (simulations)'\n"
     // Above the runaway cap the objective ranks runaways by time (search/worst_case.h).
     << "set ylabel 'objective: peak demanded |h_w|, or cap (2 - t_{cap}/T) for a runaway "
        "[N m s]'\n"
     << "plot 'best_so_far.dat' using 1:2 with steps lw 2 lc rgb '#d7191c' title 'NLopt search', "
        "\\\n     'best_so_far.dat' using 1:3 with steps lw 2 lc rgb '#2b83ba' title "
        "'random sampling'";
  if (H_max) gp << ", \\\n     " << *H_max << " with lines dt 2 lc rgb 'black' title 'H_{max}'";
  gp << "\nset output\n";
  WriteFileAtomically((fs::path(dir) / "best_so_far.gp").string(), gp.str());
  const std::string w = RunGnuplot(dir, "best_so_far.gp");
  *warning += w;
  return w.empty() ? "best_so_far.png" : "";
}

/// The design's worst case against its first varied variable (the curve's axis), designs that
/// let a case miss the time limit drawn apart.
std::string DesignCurve(const std::string& dir, const std::string& title,
                        const search::DesignResult& d, std::string* warning) {
  std::size_t axis = 0;
  while (axis + 1 < d.variables.size() && !d.variables[axis].Varied()) ++axis;
  const std::string& name = d.variables[axis].name;
  std::ostringstream dat;
  dat << "# " << name << " worst_peak_Nms objective_Nms captured_in_time\n";
  for (const search::DesignPoint& p : d.curve) {
    dat << p.values[axis] << " " << p.worst.peak_demanded_wheel_momentum << " " << p.objective
        << " " << (p.CapturedInTime() ? 1 : 0) << "\n";
  }
  WriteFileAtomically((fs::path(dir) / "design_curve.dat").string(), dat.str());
  std::string label = name;
  for (char& c : label) c = c == '_' ? ' ' : c;
  std::ostringstream gp;
  gp << GnuplotPreamble("the design curve")
     << "set logscale x\nset key center right box opaque\nset output 'design_curve.png'\n"
     << GnuplotTitle(title + ": worst-case peak wheel momentum against " + label)
     << "set xlabel '" << label << " (others at the middle of their bounds)'\n"
     << "set ylabel 'worst-case peak demanded |h_w|, objective [N m s]'\n"
     << "plot 'design_curve.dat' using 1:2 with lines lw 2 lc rgb '#d7191c' notitle, \\\n"
        "     'design_curve.dat' using 1:($4 > 0 ? $2 : 1/0) with points pt 7 ps 1.5 lc rgb "
        "'#d7191c' title 'every case captures in time', \\\n"
        "     'design_curve.dat' using 1:($4 > 0 ? 1/0 : $2) with points pt 6 ps 1.5 lc rgb "
        "'#d7191c' title 'some case misses the time limit', \\\n"
        "     'design_curve.dat' using 1:3 with linespoints dt 2 pt 2 lc rgb '#2b83ba' title "
        "'objective: worst (a runaway ranked by time) + miss penalty', \\\n"
        "     '-' using 1:2 with points pt 9 ps 2 lc rgb 'black' title 'best design'\n"
     << d.best.values[axis] << " " << d.best.worst.peak_demanded_wheel_momentum
     << "\ne\nset output\n";
  WriteFileAtomically((fs::path(dir) / "design_curve.gp").string(), gp.str());
  const std::string w = RunGnuplot(dir, "design_curve.gp");
  *warning += w;
  return w.empty() ? "design_curve.png" : "";
}

std::string SizingPlot(const std::string& dir, const std::string& title,
                       const search::SizingResult& z, std::string* warning) {
  std::ostringstream dat;
  dat << "# spin_max_deg_s required_Nms lower_bound_Nms\n";
  for (const search::SizingRow& r : z.table) {
    dat << r.spin_max_deg_s << " " << r.required_wheel_momentum << " " << r.lower_bound << "\n";
  }
  WriteFileAtomically((fs::path(dir) / "sizing_table.dat").string(), dat.str());
  if (z.table.empty()) return "";
  std::ostringstream gp;
  gp << GnuplotPreamble("the sizing table") << "set key top left\nset output 'sizing.png'\n"
     << GnuplotTitle(title + ": required wheel momentum against the largest debris spin")
     << "set xlabel 'largest debris spin [deg/s]'\nset ylabel 'H_{max} [N m s]'\n"
     << "plot 'sizing_table.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#d7191c' title "
        "'required (worst case)', \\\n     'sizing_table.dat' using 1:3 with linespoints lw 2 "
        "dt 2 pt 6 lc rgb 'black' title 'lower bound |I_C w_{DI}|'\nset output\n";
  WriteFileAtomically((fs::path(dir) / "sizing.gp").string(), gp.str());
  const std::string w = RunGnuplot(dir, "sizing.gp");
  *warning += w;
  return w.empty() ? "sizing.png" : "";
}

}  // namespace

std::vector<json> EvaluationLines(const search::CheckedWorstCase& outcome) {
  std::vector<json> lines = HistoryLines(outcome.found.search);
  for (const search::Evaluation& e : outcome.check.search.search.history) {
    json j = e.ToJson();
    j["phase"] = std::string("check_") + search::ToString(e.phase);
    j["index"] = static_cast<long>(lines.size());
    lines.push_back(j);
  }
  return lines;
}

std::vector<json> EvaluationLines(const search::SizingResult& outcome) {
  return HistoryLines(outcome.worst.search);
}

Written WriteOutputs(const OutputTarget& target, const study::WorstCaseJob& job,
                     const search::CheckedWorstCase& outcome) {
  const std::string& dir = target.directory;
  const search::WorstCaseResult& w = outcome.found;
  const search::WorstCaseCheck& check = outcome.check;
  WriteLines(dir, EvaluationLines(outcome));
  Written out;
  json files{{"evaluations", kEvaluationsFile}, {"plot_data", "best_so_far.dat"}};
  const std::string png = PlotBestSoFar(dir, target.title, w.search,
                                        job.simulation.plant.limits.wheel_momentum, &out.warning);
  if (!png.empty()) files["best_so_far"] = png;
  const search::SearchParameter* spin = job.search.uncertain.Find("debris_spin_deg_s");
  const double spin_max_deg_s =
      spin == nullptr ? job.simulation.initial.w_DI_D.norm() / kDegToRad
                      : (spin->Searched() ? spin->upper[0] : spin->fixed[0]);
  json worst = WorstJson(outcome.Reported());
  worst["found_by"] = check.counterexample ? "independent_check" : "search";
  out.result = json{{"worst", worst},
                    {"stop_reason", w.stop_reason},
                    {"evaluations", w.evaluations},
                    {"independent_check", check.ToJson()},
                    {"simulations", w.evaluations + static_cast<long>(w.search.random.size()) +
                                        check.search.evaluations},
                    {"failed_evaluations", w.search.failed},
                    {"runaway_evaluations", RunawayCount(w.search.history)},
                    {"wall_time_s", w.search.wall_time},
                    {"algorithm", job.search.optimiser.algorithm},
                    {"local_algorithm", job.search.optimiser.local_algorithm},
                    {"random", RandomJson(w)},
                    {"physical_lower_bound",
                     search::PhysicalLowerBound(job.simulation.plant.chaser.inertia_C,
                                                spin_max_deg_s * kDegToRad)},
                    {"files", files}};
  WriteReport(target, out.result);
  return out;
}

Written WriteOutputs(const OutputTarget& target, const study::DesignJob& job,
                     const search::DesignResult& d) {
  auto design_json = [&](const std::vector<double>& values) {
    return search::DesignValuesJson(d.variables, values);
  };
  // The history in design order: the curve's searches, the polish's, then the check's.
  std::vector<json> lines;
  long index = 0;
  auto add_history = [&](const std::vector<search::Evaluation>& history, const json& design) {
    for (const search::Evaluation& e : history) {
      json j = e.ToJson();
      j["index"] = index++;
      j["design"] = design;
      lines.push_back(j);
    }
  };
  for (const search::DesignPoint& p : d.curve) add_history(p.worst.search.history, design_json(p.values));
  for (const search::DesignPoint& p : d.outer) add_history(p.worst.search.history, design_json(p.values));
  if (d.check) add_history(d.check->search.search.history, design_json(d.best.values));
  if (d.baseline) {
    json own = design_json(d.baseline->values);
    own["baseline"] = true;
    add_history(d.baseline->worst.search.history, own);
    if (d.baseline_check) add_history(d.baseline_check->search.search.history, own);
  }
  WriteLines(target.directory, lines);

  auto point_json = [&](const search::DesignPoint& p) {
    return json{{"design", design_json(p.values)},
                {"worst_peak_wheel_momentum", p.worst.peak_demanded_wheel_momentum},
                {"objective", p.objective},
                {"captured_in_time", p.CapturedInTime()},
                {"cases", p.cases},
                {"missed", p.missed},
                {"evaluations", p.worst.evaluations},
                {"worst_parameters", p.worst.parameters},
                {"worst_diagnosis_reason", p.worst.worst.diagnosis_reason}};
  };
  json curve = json::array(), outer = json::array(), variables = json::array();
  for (const search::DesignPoint& p : d.curve) curve.push_back(point_json(p));
  for (const search::DesignPoint& p : d.outer) outer.push_back(point_json(p));
  for (const search::DesignVariable& v : d.variables) {
    variables.push_back({{"name", v.name}, {"min", v.min}, {"max", v.max}});
  }
  // The weights of the best design, to be given as control.sdre.Q_diagonal and R_diagonal.
  const json best_design = design_json(d.best.values);
  const scenario::SimulationSpec best_spec = search::SpecAt(
      job.simulation, search::SetAtDesign({}, d.variables, d.best.values), {},
      job.assumed_misalignment_follows_true);
  json weights = ControllerWeightsJson(best_spec.control);
  weights["source"] = "design";  // the study's weights with the best scales: not the rule's
  weights.erase("rule");
  if (const auto& rule = job.simulation.control.auto_weights) {
    weights["attitude_bandwidth_rad_s"] =
        rule->attitude_bandwidth * best_design.value("attitude_bandwidth_scale", 1.0);
    weights["translation_bandwidth_rad_s"] =
        rule->translation_bandwidth * best_design.value("translation_bandwidth_scale", 1.0);
  }
  // The study's own weights, searched and checked alike: what the design gains.
  json baseline = nullptr;
  if (d.baseline) {
    baseline = point_json(*d.baseline);  // its worst point: worst_parameters (the checked one)
    if (d.baseline_check) {
      baseline["independent_check"] = {
          {"evaluations", d.baseline_check->search.evaluations},
          {"objective", d.baseline_check->search.search.value},
          {"checked_objective", d.baseline_check->found_objective},
          {"counterexample", d.baseline_check->counterexample}};
    }
  }
  json worst = WorstJson(d.best.worst);
  worst["found_by"] = d.check && d.check->counterexample ? "independent_check" : "search";
  Written out;
  json files{{"evaluations", kEvaluationsFile}, {"plot_data", "design_curve.dat"}};
  const std::string png = DesignCurve(target.directory, target.title, d, &out.warning);
  if (!png.empty()) files["design_curve"] = png;
  out.result = json{{"variables", variables},
                    {"best_design", best_design},
                    {"best_weights", weights},
                    {"worst", worst},
                    {"objective", d.best.objective},
                    {"captured_in_time", d.best.CapturedInTime()},
                    {"cases", d.best.cases},
                    {"missed", d.best.missed},
                    {"independent_check", d.check ? d.check->ToJson() : json(nullptr)},
                    {"baseline", baseline},
                    {"stop_reason", d.stop_reason},
                    {"evaluations", d.simulations},
                    {"wall_time_s", d.wall_time},
                    {"curve", curve},
                    {"outer", outer},
                    {"files", files}};
  WriteReport(target, out.result);
  return out;
}

Written WriteOutputs(const OutputTarget& target, const study::SizingJob& job,
                     const search::SizingResult& z) {
  const std::string& dir = target.directory;
  WriteLines(dir, EvaluationLines(z));
  Written out;
  json files{{"evaluations", kEvaluationsFile}, {"plot_data", "sizing_table.dat"}};
  const std::string best = PlotBestSoFar(dir, target.title, z.worst.search, std::nullopt,
                                         &out.warning);
  if (!best.empty()) files["best_so_far"] = best;
  const std::string sizing = SizingPlot(dir, target.title, z, &out.warning);
  if (!sizing.empty()) files["sizing"] = sizing;
  json table = json::array();
  for (const search::SizingRow& r : z.table) {
    table.push_back({{"spin_max_deg_s", r.spin_max_deg_s},
                     {"required_wheel_momentum", r.required_wheel_momentum},
                     {"physical_lower_bound", r.lower_bound},
                     {"required_wheel_torque", r.required_wheel_torque},
                     {"captured", r.captured},
                     {"evaluations", r.evaluations},
                     {"worst_parameters", r.worst_parameters}});
  }
  const sim::RunMetrics& v = z.verification;
  out.result = json{{"required_wheel_momentum", z.required_wheel_momentum},
                    {"recommended_wheel_momentum", z.recommended_wheel_momentum},
                    {"required_wheel_torque", z.required_wheel_torque},
                    {"recommended_wheel_torque", z.recommended_wheel_torque},
                    {"margin", job.search.sizing.margin},
                    {"required_set_by", z.set_by_random_sample ? "random_sample" : "search"},
                    {"physical_lower_bound", z.lower_bound},
                    {"worst", WorstJson(z.worst)},
                    {"random", RandomJson(z.worst)},
                    {"verification",
                     {{"status", sim::ToString(v.status)},
                      {"captured", v.captured},
                      {"capture_time", v.captured ? json(v.capture_time) : json(nullptr)},
                      {"saturated", v.saturated},
                      {"peak_wheel_momentum", v.peak_wheel_momentum},
                      {"peak_wheel_torque", v.peak_wheel_torque},
                      {"verified", z.verified},
                      {"worst_case_captures", z.worst_case_captures}}},
                    {"table", table},
                    {"stop_reason", z.worst.stop_reason},
                    {"evaluations", z.simulations},
                    {"wall_time_s", z.wall_time},
                    {"files", files}};
  WriteReport(target, out.result);
  return out;
}

}  // namespace tumbledock::report
