#include "report/probabilistic_output.h"

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "analysis/sampling.h"
#include "core/atomic_file.h"
#include "report/gnuplot.h"
#include "scenario/case_parameters.h"
#include "scenario/run_quantity.h"

namespace tumbledock::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Optional(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json ParametersJson(const std::vector<analysis::ParameterDistribution>& uncertainty,
                    const std::vector<double>& u) {
  json p = json::object();
  for (const scenario::NamedValue& v : analysis::ParametersAtUnitPoint(uncertainty, u).values) {
    p[v.name] = v.value.size() == 1 ? json(v.value[0]) : json(v.value);
  }
  return p;
}

std::string ExceedancePlot(const std::string& dir, const std::string& title,
                           const std::string& quantity, const analysis::ReliabilityResult& r,
                           std::string* warning) {
  std::ostringstream dat;
  dat << "# threshold_t_k P(q>t_k) conditional_probability cv\n";
  double p = 1.0;
  for (const analysis::SubsetLevel& l : r.levels) {
    p *= l.conditional_probability;
    dat << l.threshold << " " << p << " " << l.conditional_probability << " "
        << l.coefficient_of_variation << "\n";
  }
  WriteFileAtomically((fs::path(dir) / "exceedance.dat").string(), dat.str());
  std::ostringstream gp;
  gp << GnuplotPreamble("the exceedance curve of subset simulation")
     << "set output 'exceedance.png'\nset logscale y\nset format y '10^{%L}'\n"
     << "set key bottom left box opaque\n"
     << "set offsets graph 0.05, graph 0.12, 0, 0\n"
     << GnuplotTitle(title + ": P(" + quantity + " > t), subset simulation levels")
     << "set xlabel " << GnuplotLiteral(quantity + " threshold t") << " noenhanced\n"
     << "set ylabel 'P(q > t)'\n"
     << "set arrow from " << r.threshold << ", graph 0 to " << r.threshold
     << ", graph 1 nohead dt 2 lw 2 lc rgb '#d7191c'\n"
     << "set label 'threshold' at " << r.threshold << ", graph 0.95 right offset -0.5,0\n"
     << "plot 'exceedance.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#2b83ba' title "
        "'subset simulation (cumulative)'";
  if (r.crude && r.crude->failures > 0) {
    gp << ", \\\n     '-' using 1:2:3:4 with yerrorbars pt 5 ps 1.5 lc rgb 'black' title "
          "'crude Monte Carlo, same cost (95 % CP)'\n"
       << r.threshold << " " << r.crude->interval.estimate << " " << r.crude->interval.lower
       << " " << r.crude->interval.upper << "\ne\n";
  } else if (r.crude) {
    gp << ", \\\n     '-' using 1:2 with points pt 11 ps 2 lc rgb 'black' title "
          "'crude Monte Carlo, same cost: no failure (95 % upper bound)'\n"
       << r.threshold << " " << r.crude->interval.upper << "\ne\n";
  } else {
    gp << "\n";
  }
  gp << "set output\n";
  WriteFileAtomically((fs::path(dir) / "exceedance.gp").string(), gp.str());
  const std::string w = RunGnuplot(dir, "exceedance.gp");
  *warning += w;
  return w.empty() ? "exceedance.png" : "";
}

std::string SobolPlot(const std::string& dir, const std::string& title,
                      const analysis::SensitivityResult& r, const analysis::OutputSensitivity& o,
                      std::string* warning) {
  const std::string stem = "sobol_" + o.output;
  std::ostringstream dat;
  dat << "# input first lower upper total lower upper\n";
  for (std::size_t j = 0; j < r.inputs.size(); ++j) {
    // Input names come from the case-parameter catalogue (letters, digits, _ and [ ]).
    dat << "\"" << r.inputs[j] << "\" " << o.first[j].value << " " << o.first[j].lower << " "
        << o.first[j].upper << " " << o.total[j].value << " " << o.total[j].lower << " "
        << o.total[j].upper << "\n";
  }
  WriteFileAtomically((fs::path(dir) / (stem + ".dat")).string(), dat.str());
  std::ostringstream gp;
  gp << GnuplotPreamble("Sobol' indices of " + o.output)
     << "set output '" << stem << ".png'\n"
     << GnuplotTitle(title + ": Sobol' indices of " + o.output + " (" +
                     analysis::ToString(r.settings.estimator) + ", N = " +
                     std::to_string(r.settings.base_samples) + ", bootstrap " +
                     std::to_string(static_cast<int>(r.settings.confidence * 100 + 0.5)) + " %)")
     << "set style data histograms\nset style histogram errorbars gap 2 lw 1\n"
     << "set style fill solid 0.7 border -1\nset boxwidth 0.9\n"
     << "set xtics noenhanced rotate by -25 scale 0\nset yrange [-0.05:1.05]\n"
     << "set ylabel 'share of the variance'\nset key top right box opaque\n"
     << "plot '" << stem << ".dat' using 2:3:4:xtic(1) lc rgb '#2b83ba' title 'first order S_j', \\\n"
     << "     '' using 5:6:7 lc rgb '#d7191c' title 'total S_{Tj}'\nset output\n";
  WriteFileAtomically((fs::path(dir) / (stem + ".gp")).string(), gp.str());
  const std::string w = RunGnuplot(dir, stem + ".gp");
  *warning += w;
  return w.empty() ? stem + ".png" : "";
}

json IndicesJson(const std::vector<std::string>& inputs,
                 const std::vector<analysis::SobolIndex>& indices) {
  json out = json::object();
  for (std::size_t j = 0; j < indices.size(); ++j) {
    out[inputs[j]] = {{"value", indices[j].value},
                      {"lower", indices[j].lower},
                      {"upper", indices[j].upper}};
  }
  return out;
}

/// A parameter's coordinates (name or name[...]) of the inputs, in order.
std::vector<std::size_t> CoordinatesOf(const std::vector<std::string>& inputs, const std::string& name) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < inputs.size(); ++j) {
    if (inputs[j] == name || inputs[j].rfind(name + "[", 0) == 0) out.push_back(j);
  }
  return out;
}

/// Per parameter of several coordinates (a direction, a vector): bounds of its own total index
/// from its coordinates' — the group's total effect holds each member's (≥ the largest) and at most
/// all of theirs (≤ the sum, and ≤ 1) — and the sum of their first-order indices (a lower bound of
/// the group's first-order index: the group's main effect includes its members' and their joint
/// one). Estimates of bounds, not estimates of the group index.
json ParameterBounds(const std::vector<analysis::ParameterDistribution>& uncertainty,
                     const std::vector<std::string>& inputs, const analysis::OutputSensitivity& o) {
  json out = json::object();
  for (const analysis::ParameterDistribution& p : uncertainty) {
    const std::vector<std::size_t> c = CoordinatesOf(inputs, p.name);
    if (c.size() < 2) continue;
    double largest = -1e300, sum_total = 0.0, sum_first = 0.0;
    for (std::size_t j : c) {
      largest = std::max(largest, o.total[j].value);
      sum_total += o.total[j].value;
      sum_first += o.first[j].value;
    }
    out[p.name] = {{"coordinates", c.size()},
                   {"total_at_least", largest},
                   {"total_at_most", std::min(1.0, sum_total)},
                   {"first_at_least", sum_first}};
  }
  return out;
}

}  // namespace

json SensitivityDrivers(const analysis::SensitivityResult& r, std::size_t per_output) {
  json drivers = json::array();
  for (const analysis::OutputSensitivity& o : r.outputs) {
    if (!o.defined) continue;
    std::vector<std::size_t> order(r.inputs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return o.total[a].value > o.total[b].value;
    });
    for (std::size_t k = 0; k < std::min(per_output, order.size()); ++k) {
      const std::size_t j = order[k];
      drivers.push_back({{"output", o.output},
                         {"input", r.inputs[j]},
                         {"total", o.total[j].value},
                         {"first", o.first[j].value}});
    }
  }
  return drivers;
}

Written WriteOutputs(const OutputTarget& target, const study::ReliabilityJob& job,
                     const analysis::ReliabilityResult& r) {
  Written out;
  const std::string quantity = scenario::ToString(job.reliability.quantity);
  json files = json::object();
  const std::string png = ExceedancePlot(target.directory, target.title, quantity, r, &out.warning);
  if (!png.empty()) files["exceedance"] = png;
  json levels = json::array();
  for (const analysis::SubsetLevel& l : r.levels) {
    levels.push_back({{"threshold", l.threshold},
                      {"conditional_probability", l.conditional_probability},
                      {"coefficient_of_variation", l.coefficient_of_variation}});
  }
  json failures = json::array();
  for (const analysis::FailurePoint& f : r.most_likely_failures) {
    failures.push_back({{"distance_standard_normal", f.distance},
                        {"value", f.value >= analysis::kFailureValue ? json(nullptr) : json(f.value)},
                        {"parameters", ParametersJson(job.uncertainty, f.u)}});
  }
  json crude = nullptr;
  if (r.crude) {
    crude = {{"samples", r.crude->samples},
             {"failures", r.crude->failures},
             {"estimate", r.crude->interval.estimate},
             {"lower_95", r.crude->interval.lower},
             {"upper_95", r.crude->interval.upper},
             {"coefficient_of_variation", Optional(r.crude->coefficient_of_variation)}};
  }
  const analysis::ReliabilitySettings& s = job.reliability.settings;
  out.result = json{
      {"quantity", quantity},
      {"threshold", r.threshold},
      {"method", "subset_simulation"},
      {"probability", r.probability},
      {"coefficient_of_variation", r.coefficient_of_variation},
      {"reached_threshold", r.reached_threshold},
      {"simulations", r.simulations},
      {"levels", levels},
      {"most_likely_failures", failures},
      {"crude", crude},
      {"crude_cv_at_estimate", Optional(r.crude_cv_at_estimate)},
      {"variance_reduction", Optional(r.variance_reduction)},
      {"non_finite", r.non_finite},
      {"inputs", analysis::UnitCoordinateNames(job.uncertainty)},
      {"settings",
       {{"samples_per_level", s.samples_per_level},
        {"conditional_probability", s.conditional_probability},
        {"proposal_range", s.proposal_range},
        {"max_levels", s.max_levels}}},
      {"interpretation",
       std::string("P(") + quantity + " > " + std::to_string(r.threshold) +
           ") over the campaign section's distributions, every run with the actuator limits "
           "lifted (the quantity is a demand); a run that failed numerically counts as exceeding." +
           (r.reached_threshold ? ""
                                : " The levels stopped at the smallest resolvable probability "
                                  "before reaching the threshold: the estimate is an upper "
                                  "bound.")},
      {"wall_time_s", r.wall_time},
      {"files", files}};
  WriteReport(target, out.result);
  return out;
}

Written WriteOutputs(const OutputTarget& target, const study::SensitivityJob& job,
                     const analysis::SensitivityResult& r) {
  Written out;
  json files = json::object();
  json outputs = json::object();
  for (const analysis::OutputSensitivity& o : r.outputs) {
    json entry{{"mean", o.mean},
               {"variance", o.variance},
               {"defined", o.defined},
               {"non_finite", o.non_finite}};
    if (o.defined) {
      entry["first_order"] = IndicesJson(r.inputs, o.first);
      entry["total_order"] = IndicesJson(r.inputs, o.total);
      entry["parameters"] = ParameterBounds(job.uncertainty, r.inputs, o);
      const std::string png = SobolPlot(target.directory, target.title, r, o, &out.warning);
      if (!png.empty()) files["sobol_" + o.output] = png;
    }
    outputs[o.output] = entry;
  }
  out.result = json{{"inputs", r.inputs},
                    {"estimator", analysis::ToString(r.settings.estimator)},
                    {"base_samples", r.settings.base_samples},
                    {"bootstrap", r.settings.bootstrap},
                    {"confidence", r.settings.confidence},
                    {"simulations", r.simulations},
                    {"outputs", outputs},
                    {"drivers", SensitivityDrivers(r, 2)},
                    {"interpretation",
                     "Sobol' first-order (alone) and total (with interactions) shares of each "
                     "output's variance over the campaign section's distributions, per unit "
                     "coordinate (a sphere direction has two: polar and azimuth), every run with "
                     "the actuator limits lifted; intervals by bootstrap. A run without a value "
                     "(numerical failure) takes the output's largest value (non_finite)."},
                    {"wall_time_s", r.wall_time},
                    {"files", files}};
  WriteReport(target, out.result);
  return out;
}

}  // namespace tumbledock::report
