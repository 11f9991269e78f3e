#include "app/search_commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/constants.h"
#include "report/gnuplot.h"
#include "report/report_writer.h"
#include "search/design.h"
#include "search/sizing.h"
#include "search/worst_case.h"
#include "search/worst_case_check.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char kEvaluationsFile[] = "evaluations.jsonl";

/// evaluations.jsonl while the search runs: each evaluation appended (and flushed) as it
/// finishes; Finalise() replaces it atomically by the history in index order.
class EvaluationJournal {
 public:
  EvaluationJournal(const std::string& dir, const std::string& label, bool quiet)
      : path_((fs::path(dir) / kEvaluationsFile).string()), label_(label), quiet_(quiet),
        out_(path_, std::ios::trunc), t0_(std::chrono::steady_clock::now()) {}

  /// Called under the optimiser's lock.
  void Add(const search::Evaluation& e) {
    out_ << e.ToJson().dump() << "\n" << std::flush;
    ++count_;
    if (e.phase != search::Phase::kRandom && (count_ == 1 || e.value > best_)) best_ = e.value;
    const double t = Seconds();
    if (!quiet_ && t >= next_progress_) {
      std::cerr << label_ << ": " << count_ << " evaluations in " << static_cast<int>(t)
                << " s (" << search::ToString(e.phase) << "), worst so far " << best_
                << " N·m·s\n";
      next_progress_ = t + 10.0;
    }
  }
  search::Progress Observer() {
    return [this](const search::Evaluation& e) { Add(e); };
  }
  void Finalise(const std::vector<json>& lines) {
    out_.close();
    std::string text;
    for (const json& l : lines) text += l.dump() + "\n";
    WriteFileAtomically(path_, text);
  }
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::string path_, label_;
  bool quiet_;
  std::ofstream out_;
  std::chrono::steady_clock::time_point t0_;
  long count_ = 0;
  double best_ = 0.0;
  double next_progress_ = 0.0;
};

search::WorstCaseSettings SettingsOf(const study::Study& s) {
  search::WorstCaseSettings w;
  w.optimiser = s.search.optimiser;
  w.assumed_misalignment_follows_true = s.assumed_misalignment_follows_true;
  w.runaway_wheel_momentum = s.search.runaway_wheel_momentum;
  w.runaway_factor = s.search.runaway_factor;
  w.warm_starts = s.search.warm_starts;  // /search/warm_starts (study/search_spec.h)
  return w;
}

std::vector<json> HistoryLines(const search::OptimiseResult& r) {
  std::vector<json> lines;
  for (const search::Evaluation& e : r.history) lines.push_back(e.ToJson());
  for (const search::Evaluation& e : r.random) lines.push_back(e.ToJson());
  return lines;
}

json WorstJson(const search::WorstCaseResult& w) {
  json j = w.worst.ToJson();
  j["x"] = w.x;
  j["peak_wheel_momentum"] = w.peak_demanded_wheel_momentum;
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
  gp << "set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'\nset grid\n"
     << "set key bottom right\nset output 'best_so_far.png'\n"
     << report::GnuplotTitle(title + ": worst case found so far") << "set xlabel 'evaluations (simulations)'\n"
     // Above the runaway cap the objective ranks runaways by time (search/worst_case.h).
     << "set ylabel 'objective: peak demanded |h_w|, or cap (2 - t_{cap}/T) for a runaway "
        "[N m s]'\n"
     << "plot 'best_so_far.dat' using 1:2 with steps lw 2 lc rgb '#d7191c' title 'NLopt search', "
        "\\\n     'best_so_far.dat' using 1:3 with steps lw 2 lc rgb '#2b83ba' title "
        "'random sampling'";
  if (H_max) gp << ", \\\n     " << *H_max << " with lines dt 2 lc rgb 'black' title 'H_{max}'";
  gp << "\nset output\n";
  WriteFileAtomically((fs::path(dir) / "best_so_far.gp").string(), gp.str());
  *warning = report::RunGnuplot(dir, "best_so_far.gp");
  return warning->empty() ? "best_so_far.png" : "";
}

void Finish(const study::Study& s, const std::string& dir, report::Provenance provenance,
            const json& result, bool quiet, const std::string& summary) {
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, study::ToString(s.kind), s.resolved, provenance, result);
  if (!quiet) {
    std::cerr << s.name << ": " << summary << "\nwrote " << (fs::path(dir) / "report.json").string()
              << "\n";
  }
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

}  // namespace

int RunWorstCase(const study::Study& s, const std::string& dir, const RunOptions& options,
                 report::Provenance provenance) {
  EvaluationJournal journal(dir, s.name, options.quiet);
  const search::WorstCaseResult w =
      search::FindWorstCase(s.simulation, s.search.uncertain, SettingsOf(s), s.seed,
                            provenance.threads, journal.Observer());
  if (!options.quiet) std::cerr << s.name << ": independent check of the worst case ...\n";
  const search::WorstCaseCheck check = search::CheckWorstCase(
      s.simulation, s.search.uncertain, SettingsOf(s), w, s.seed, provenance.threads);
  // The journal holds every evaluation of the run, the check's too (phase "check_…"), so that
  // whoever reads the evidence (feasibility) sees all of it.
  std::vector<json> lines = HistoryLines(w.search);
  for (const search::Evaluation& e : check.search.search.history) {
    json j = e.ToJson();
    j["phase"] = std::string("check_") + search::ToString(e.phase);
    j["index"] = static_cast<long>(lines.size());
    lines.push_back(j);
  }
  journal.Finalise(lines);
  // A larger point found by the check is the better lower bound of the worst case: reported.
  const search::WorstCaseResult& reported = check.counterexample ? check.search : w;
  std::string warning;
  json files{{"evaluations", kEvaluationsFile}, {"plot_data", "best_so_far.dat"}};
  const std::string png = PlotBestSoFar(dir, s.name, w.search, s.simulation.plant.limits.wheel_momentum,
                                        &warning);
  if (!png.empty()) files["best_so_far"] = png;
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  const search::SearchParameter* spin = s.search.uncertain.Find("debris_spin_deg_s");
  const double spin_max_deg_s =
      spin == nullptr ? s.simulation.initial.w_DI_D.norm() / kDegToRad
                      : (spin->Searched() ? spin->upper[0] : spin->fixed[0]);
  json worst = WorstJson(reported);
  worst["found_by"] = check.counterexample ? "independent_check" : "search";
  json result{{"worst", worst},
              {"stop_reason", w.stop_reason},
              {"evaluations", w.evaluations},
              {"independent_check", check.ToJson()},
              {"simulations", w.evaluations + static_cast<long>(w.search.random.size()) +
                                  check.search.evaluations},
              {"failed_evaluations", w.search.failed},
              {"runaway_evaluations", RunawayCount(w.search.history)},
              {"wall_time_s", w.search.wall_time},
              {"algorithm", s.search.optimiser.algorithm},
              {"local_algorithm", s.search.optimiser.local_algorithm},
              {"random", RandomJson(w)},
              {"physical_lower_bound",
               search::PhysicalLowerBound(s.simulation.plant.chaser.inertia_C,
                                          spin_max_deg_s * kDegToRad)},
              {"files", files}};
  std::ostringstream summary;
  summary << "worst peak demanded wheel momentum " << reported.peak_demanded_wheel_momentum
          << " N·m·s" << (reported.saturated ? " (saturates)" : "") << " after " << w.evaluations
          << " evaluations in " << w.search.wall_time << " s; independent check ("
          << check.search.evaluations << " evaluations): "
          << (check.counterexample ? "found a worse point, reported" : "no worse point");
  if (w.random_worst) {
    summary << "; random sampling of the same size: " << w.random_worst->peak_demanded_wheel_momentum;
  }
  Finish(s, dir, provenance, result, options.quiet, summary.str());
  return kExitSuccess;
}

int RunDesign(const study::Study& s, const std::string& dir, const RunOptions& options,
              report::Provenance provenance) {
  EvaluationJournal journal(dir, s.name, options.quiet);
  std::vector<json> lines;
  std::mutex lines_mutex;
  const search::DesignResult d =
      search::OptimiseDesign(s.simulation, s.search.uncertain, s.search.design, SettingsOf(s),
                             s.seed, provenance.threads, journal.Observer());
  // The history in design order: the curve's searches, then the polish's.
  long index = 0;
  auto add_point = [&](const search::DesignPoint& p) {
    for (const search::Evaluation& e : p.worst.search.history) {
      json j = e.ToJson();
      j["index"] = index++;
      j["design"] = {{"R_wheel", p.R_wheel}, {"R_thrust", p.R_thrust}};
      lines.push_back(j);
    }
  };
  for (const search::DesignPoint& p : d.curve) add_point(p);
  for (const search::DesignPoint& p : d.outer) add_point(p);
  journal.Finalise(lines);

  auto point_json = [](const search::DesignPoint& p) {
    return json{{"R_wheel", p.R_wheel},
                {"R_thrust", p.R_thrust},
                {"worst_peak_wheel_momentum", p.worst.peak_demanded_wheel_momentum},
                {"objective", p.objective},
                {"captured_in_time", p.captured_in_time},
                {"evaluations", p.worst.evaluations},
                {"worst_parameters", p.worst.parameters}};
  };
  json curve = json::array(), outer = json::array();
  std::ostringstream dat;
  dat << "# R_wheel worst_peak_Nms objective_Nms\n";
  for (const search::DesignPoint& p : d.curve) {
    curve.push_back(point_json(p));
    dat << p.R_wheel << " " << p.worst.peak_demanded_wheel_momentum << " " << p.objective << "\n";
  }
  for (const search::DesignPoint& p : d.outer) outer.push_back(point_json(p));
  WriteFileAtomically((fs::path(dir) / "design_curve.dat").string(), dat.str());
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'\nset grid\n"
     << "set logscale x\nset key top right\nset output 'design_curve.png'\n"
     << report::GnuplotTitle(s.name + ": worst-case peak wheel momentum against R_wheel")
     << "set xlabel 'R_wheel (R~)'\nset ylabel 'worst-case peak demanded |h_w| [N m s]'\n"
     << "plot 'design_curve.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#d7191c' title "
        "'worst case', \\\n     '-' using 1:2 with points pt 9 ps 2 lc rgb 'black' title 'R*'\n"
     << d.best_R_wheel << " " << d.best.worst.peak_demanded_wheel_momentum << "\ne\nset output\n";
  WriteFileAtomically((fs::path(dir) / "design_curve.gp").string(), gp.str());
  std::string warning = report::RunGnuplot(dir, "design_curve.gp");
  json files{{"evaluations", kEvaluationsFile}, {"plot_data", "design_curve.dat"}};
  if (warning.empty()) files["design_curve"] = "design_curve.png";
  else std::cerr << "warning: " << warning << "\n";
  json result{{"best_R", {{"R_wheel", d.best_R_wheel}, {"R_thrust", d.best_R_thrust}}},
              {"worst", WorstJson(d.best.worst)},
              {"objective", d.best.objective},
              {"captured_in_time", d.best.captured_in_time},
              {"stop_reason", d.stop_reason},
              {"evaluations", d.simulations},
              {"wall_time_s", d.wall_time},
              {"curve", curve},
              {"outer", outer},
              {"files", files}};
  std::ostringstream summary;
  summary << "R* = (R_wheel " << d.best_R_wheel << ", R_thrust " << d.best_R_thrust
          << "), worst-case peak " << d.best.worst.peak_demanded_wheel_momentum << " N·m·s; "
          << d.simulations << " simulations in " << d.wall_time << " s";
  Finish(s, dir, provenance, result, options.quiet, summary.str());
  return kExitSuccess;
}

int RunSizing(const study::Study& s, const std::string& dir, const RunOptions& options,
              report::Provenance provenance) {
  EvaluationJournal journal(dir, s.name, options.quiet);
  const search::SizingResult z =
      search::SizeWheel(s.simulation, s.search.uncertain, s.search.sizing, SettingsOf(s), s.seed,
                        provenance.threads, journal.Observer());
  journal.Finalise(HistoryLines(z.worst.search));
  std::string warning;
  json files{{"evaluations", kEvaluationsFile}, {"plot_data", "sizing_table.dat"}};
  const std::string png = PlotBestSoFar(dir, s.name, z.worst.search, std::nullopt, &warning);
  if (!png.empty()) files["best_so_far"] = png;
  json table = json::array();
  std::ostringstream dat;
  dat << "# spin_max_deg_s required_Nms lower_bound_Nms\n";
  for (const search::SizingRow& r : z.table) {
    table.push_back({{"spin_max_deg_s", r.spin_max_deg_s},
                     {"required_wheel_momentum", r.required_wheel_momentum},
                     {"physical_lower_bound", r.lower_bound},
                     {"required_wheel_torque", r.required_wheel_torque},
                     {"captured", r.captured},
                     {"evaluations", r.evaluations},
                     {"worst_parameters", r.worst_parameters}});
    dat << r.spin_max_deg_s << " " << r.required_wheel_momentum << " " << r.lower_bound << "\n";
  }
  WriteFileAtomically((fs::path(dir) / "sizing_table.dat").string(), dat.str());
  if (!z.table.empty()) {
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'\nset grid\n"
       << "set key top left\nset output 'sizing.png'\n"
       << report::GnuplotTitle(s.name + ": required wheel momentum against the largest debris spin")
       << "set xlabel 'largest debris spin [deg/s]'\nset ylabel 'H_{max} [N m s]'\n"
       << "plot 'sizing_table.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#d7191c' title "
          "'required (worst case)', \\\n     'sizing_table.dat' using 1:3 with linespoints lw 2 "
          "dt 2 pt 6 lc rgb 'black' title 'lower bound |I_C w_{DI}|'\nset output\n";
    WriteFileAtomically((fs::path(dir) / "sizing.gp").string(), gp.str());
    const std::string w2 = report::RunGnuplot(dir, "sizing.gp");
    if (w2.empty()) files["sizing"] = "sizing.png";
    else warning += w2;
  }
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  const sim::RunMetrics& v = z.verification;
  json result{{"required_wheel_momentum", z.required_wheel_momentum},
              {"recommended_wheel_momentum", z.recommended_wheel_momentum},
              {"required_wheel_torque", z.required_wheel_torque},
              {"recommended_wheel_torque", z.recommended_wheel_torque},
              {"margin", s.search.sizing.margin},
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
  std::ostringstream summary;
  summary << "required H_max " << z.required_wheel_momentum << " N·m·s (lower bound "
          << z.lower_bound << "), recommended " << z.recommended_wheel_momentum
          << " N·m·s and " << z.recommended_wheel_torque << " N·m; verification "
          << (z.verified ? "no saturation" : "FAILED (saturates)")
          << (z.worst_case_captures ? ", worst case captures"
                                    : ", worst case does NOT capture within the time limit "
                                      "whatever the wheel")
          << "; " << z.simulations
          << " simulations in " << z.wall_time << " s";
  Finish(s, dir, provenance, result, options.quiet, summary.str());
  return z.verified ? kExitSuccess : kExitFailure;
}

}  // namespace tumbledock::app
