#include "report/campaign_output.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include "analysis/statistics.h"
#include "core/atomic_file.h"
#include "core/safe_file.h"
#include "report/gnuplot.h"

namespace tumbledock::report {
namespace {

using nlohmann::json;

/// Bytes of campaign_cases.dat gathered before each write: few system calls, bounded memory.
constexpr std::size_t kDataBlock = 1 << 20;

/// The value of component `k` of parameter `name` in a record (NaN when absent).
double Component(const analysis::CaseRecord& r, const std::string& name, std::size_t k) {
  for (const scenario::NamedValue& v : r.parameters) {
    if (v.name == name && k < v.value.size()) return v.value[k];
  }
  return std::numeric_limits<double>::quiet_NaN();
}

struct ComponentRef {
  std::string label;  ///< "name" or "name[k]"
  std::string name;
  std::size_t k = 0;
};

std::vector<ComponentRef> Components(const analysis::CampaignDesign& design) {
  std::vector<ComponentRef> out;
  if (design.kind == analysis::CampaignKind::kSweep) {
    for (const analysis::GridAxis& a : design.grid) {
      if (a.values.size() > 1) out.push_back({a.name, a.name, 0});
    }
    return out;
  }
  for (const analysis::ParameterDistribution& p : design.parameters) {
    if (p.kind == analysis::DistributionKind::kFixed) continue;
    const int n = p.kind == analysis::DistributionKind::kSphere ? 3 : p.size;
    for (int k = 0; k < n; ++k) {
      out.push_back({n == 1 ? p.name : p.name + "[" + std::to_string(k) + "]", p.name,
                     static_cast<std::size_t>(k)});
    }
  }
  return out;
}

std::string Safe(const std::string& label) {
  std::string s;
  for (char c : label) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

/// " text" appended (piece by piece: GCC 12 warns falsely on `" " + std::string` in a loop).
void AppendColumn(std::string* row, const std::string& text) {
  row->push_back(' ');
  row->append(text);
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

}  // namespace

std::vector<std::string> VariedComponents(const analysis::CampaignDesign& design) {
  std::vector<std::string> labels;
  for (const ComponentRef& c : Components(design)) labels.push_back(c.label);
  return labels;
}

std::vector<std::string> PlotCampaign(const std::string& directory, const std::string& title,
                                      const analysis::CampaignDesign& design,
                                      const analysis::RecordSource& records,
                                      std::string* warning) {
  const std::vector<ComponentRef> components = Components(design);
  const std::filesystem::path dir(directory);
  // Columns: 1 index, 2 feasible, 3 peak |h_w|, 4 H_max, 5.. varied components. Streamed to the
  // file in blocks (atomically: a temporary file renamed at the end), one row in memory at a time.
  {
    TemporaryFile file((dir / "campaign_cases.dat").string());
    std::string block = "# index feasible peak_wheel_momentum_Nms wheel_momentum_max_Nms";
    for (const ComponentRef& c : components) AppendColumn(&block, c.label);
    block += "\n";
    records([&](const analysis::CaseRecord& r) {
      block += std::to_string(r.index);
      AppendColumn(&block, r.Feasible() ? "1" : "0");
      AppendColumn(&block, Num(r.has_metrics ? r.peak_wheel_momentum : std::nan("")));
      AppendColumn(&block, Num(r.wheel_momentum_limit ? *r.wheel_momentum_limit : std::nan("")));
      for (const ComponentRef& c : components) AppendColumn(&block, Num(Component(r, c.name, c.k)));
      block += "\n";
      if (block.size() >= kDataBlock) {
        file.Write(block);
        block.clear();
      }
    });
    file.Write(block);
    file.Commit();
  }

  const std::string feasible_points =
      "'campaign_cases.dat' using %X%:($2 == 1 ? $3 : NaN) with points pt 7 ps 0.8 lc rgb "
      "'#1a9641' title 'feasible (captured, not saturated)', \\\n"
      "     'campaign_cases.dat' using %X%:($2 == 0 ? $3 : NaN) with points pt 7 ps 0.8 lc rgb "
      "'#d7191c' title 'infeasible'";
  auto with_x = [&](const std::string& x) {
    std::string s = feasible_points;
    for (std::size_t p = s.find("%X%"); p != std::string::npos; p = s.find("%X%")) {
      s.replace(p, 3, x);
    }
    return s;
  };

  std::ostringstream gp;
  gp << GnuplotPreamble("campaign figures from campaign_cases.dat") << "set key outside right top\n";
  std::vector<std::string> files;
  // Peak per case against H_max (Figs. 10, 11, 15, 16).
  gp << "\nset output 'peak_wheel_momentum_cases.png'\n"
     << GnuplotTitle(title + ": peak wheel momentum per case (cf. paper Figs. 10, 11, 15, 16)")
     << "set xlabel 'case'\nset ylabel 'peak |h_w| [N m s]'\nplot " << with_x("1")
     << ", \\\n     'campaign_cases.dat' using 1:4 with steps lw 2 dt 2 lc rgb 'black' title "
        "'H_{max}'\n";
  files.push_back("peak_wheel_momentum_cases.png");
  for (std::size_t i = 0; i < components.size(); ++i) {
    const std::string file = "peak_vs_" + Safe(components[i].label) + ".png";
    const std::string x = "" + std::to_string(5 + i);
    gp << "\nset output '" << file << "'\n"
       << GnuplotTitle(title + ": peak wheel momentum vs " + components[i].label) << "set xlabel "
       << GnuplotLiteral(components[i].label) << " noenhanced\nset ylabel 'peak |h_w| [N m s]'\nplot " << with_x(x)
       << ", \\\n     'campaign_cases.dat' using " << x
       << ":4 with points pt 1 ps 0.5 lc rgb 'black' title 'H_{max}'\n";
    files.push_back(file);
  }
  if (components.size() >= 2) {
    gp << "\nset output 'feasible_plane.png'\n"
       << GnuplotTitle(title + ": feasible and infeasible cases") << "set xlabel "
       << GnuplotLiteral(components[0].label) << " noenhanced\nset ylabel "
       << GnuplotLiteral(components[1].label) << " noenhanced\n"
       << "plot 'campaign_cases.dat' using 5:($2 == 1 ? $6 : NaN) with points pt 7 ps 0.8 lc rgb "
          "'#1a9641' title 'feasible', \\\n     'campaign_cases.dat' using 5:($2 == 0 ? $6 : NaN) "
          "with points pt 7 ps 0.8 lc rgb '#d7191c' title 'infeasible'\n";
    files.push_back("feasible_plane.png");
  }
  if (design.kind == analysis::CampaignKind::kSweep && !components.empty()) {
    // The sweep curve (Fig. 17): the peak along the last varied axis (one curve when 1-D).
    const std::size_t last = components.size() - 1;
    const std::string x = std::to_string(5 + last);
    gp << "\nset output 'sweep.png'\n"
       << GnuplotTitle(title + ": peak wheel momentum along the sweep (cf. paper Fig. 17)")
       << "set xlabel " << GnuplotLiteral(components[last].label) << " noenhanced\nset ylabel 'peak |h_w| [N m s]'\n"
       << "plot 'campaign_cases.dat' using " << x << ":3 with linespoints lw 2 pt 7 lc rgb "
          "'#2b83ba' title 'peak |h_w|', \\\n     'campaign_cases.dat' using " << x
       << ":4 with lines dt 2 lw 2 lc rgb 'black' title 'H_{max}', \\\n     " << with_x(x) << "\n";
    files.push_back("sweep.png");
  }
  gp << "set output\n";
  WriteFileAtomically((dir / "campaign_plots.gp").string(), gp.str());
  *warning = RunGnuplot(directory, "campaign_plots.gp");
  if (!warning->empty()) return {};
  return files;
}

json CampaignResultJson(const analysis::CampaignDesign& design, const analysis::CampaignRun& run,
                        const json& files) {
  json summary = analysis::Summarise(run.Records(), design.cases);
  if (design.kind == analysis::CampaignKind::kSweep) {
    // A sweep's grid is small; its curve is part of the report, one point a case.
    json curve = json::array();
    run.Records()([&](const analysis::CaseRecord& r) {
      json point = json::object();
      for (const scenario::NamedValue& v : r.parameters) point[v.name] = v.value.at(0);
      point["peak_wheel_momentum"] = r.has_metrics ? json(r.peak_wheel_momentum) : json(nullptr);
      point["status"] = r.status;
      point["feasible"] = r.Feasible();
      curve.push_back(point);
    });
    summary["sweep_curve"] = curve;
  }
  const json campaign{
      {"kind", analysis::ToString(design.kind)},
      {"sampling", design.kind == analysis::CampaignKind::kSweep
                       ? std::string("grid")
                       : std::string(analysis::ToString(design.sampling))},
      {"cases", design.cases},
      {"complete", run.complete},
      {"resumed_cases", run.resumed},
      {"ran_cases", run.ran},
      {"cases_per_second", run.ran > 0 && run.wall_time > 0
                               ? json(static_cast<double>(run.ran) / run.wall_time)
                               : json(nullptr)},
      {"varied", VariedComponents(design)},
      {"peak_definition",
       "max |h_w| over the run under the case's own wheel limits: a saturated case reports the "
       "envelope it was held on, not the momentum it would have demanded"},
  };
  return json{{"campaign", campaign}, {"summary", summary}, {"files", files}};
}

Written WriteOutputs(const OutputTarget& target, const study::CampaignJob& job,
                     const analysis::CampaignRun& outcome) {
  nlohmann::json files{{"cases", analysis::kJournalFile},
                       {"study_copy", analysis::kStudyCopyFile},
                       {"plot_data", "campaign_cases.dat"}};
  Written out;
  for (const std::string& f :
       PlotCampaign(target.directory, target.title, job.campaign, outcome.Records(), &out.warning)) {
    files[std::filesystem::path(f).stem().string()] = f;
  }
  out.result = CampaignResultJson(job.campaign, outcome, files);
  WriteReport(target, out.result);
  return out;
}

}  // namespace tumbledock::report
