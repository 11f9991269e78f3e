// Kind feasibility (app/run_job.h): each part is a study of its own kind, bound from the
// feasibility study's sections (study/feasibility_parts.h), run and written into its folder like
// any study; its typed outcome feeds the one body of evidence and its quality gate; then the
// verdict (feasibility/feasibility_outcome.h).
#include <algorithm>
#include <filesystem>

#include "app/commands.h"
#include "app/progress_printer.h"
#include "app/restart_journal.h"
#include "app/run_job.h"
#include "feasibility/part_quality.h"
#include "report/html_report.h"
#include "scenario/run_quantity.h"
#include "study/feasibility_parts.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using feasibility::EvidenceRecord;
using feasibility::PartOutcome;
using nlohmann::json;

/// The campaign's records that are points of the search's uncertain set, largest wheel demand
/// first (captured or not: the search must reach the campaign's largest demand).
std::vector<const EvidenceRecord*> CampaignPointsInSet(const std::vector<EvidenceRecord>& evidence,
                                                       const search::UncertainSet& set) {
  std::vector<const EvidenceRecord*> in_set;
  for (const EvidenceRecord& r : evidence) {
    if (r.source != "montecarlo" || !r.peak_wheel_momentum) continue;
    std::string why;
    if (!search::CoordinatesOf(set, r.parameters, &why).empty()) in_set.push_back(&r);
  }
  std::stable_sort(in_set.begin(), in_set.end(), [](const EvidenceRecord* a, const EvidenceRecord* b) {
    return *a->peak_wheel_momentum > *b->peak_wheel_momentum;
  });
  return in_set;
}

/// What the parts hand on: the evidence so far, the campaign's warm starts and largest demand.
struct Composition {
  const study::Study& study;
  bool box_envelope = false;
  feasibility::FeasibilityOutcome* out = nullptr;
  json warm_starts = json::array();
  std::optional<double> campaign_largest_in_set;
};

/// Each part kind's records and quality gate, from its typed outcome.
std::vector<EvidenceRecord> Absorb(const scenario::SimulationRun& run, PartOutcome* p,
                                   Composition* c) {
  std::vector<EvidenceRecord> records{feasibility::FromRunMetrics(run.metrics, p->name, c->box_envelope)};
  p->quality = feasibility::SimulationQuality(records, p->name);
  return records;
}

std::vector<EvidenceRecord> Absorb(const analysis::CampaignRun& run, PartOutcome* p,
                                   Composition* c) {
  std::vector<EvidenceRecord> records;
  run.Records()([&](const analysis::CaseRecord& r) {
    records.push_back(feasibility::FromCampaignRecord(json::parse(r.line), p->name, c->box_envelope));
  });
  p->quality = feasibility::CampaignQuality(run, c->study.campaign.cases, records, p->name);
  if (c->study.resolved.contains("search")) {
    const std::vector<const EvidenceRecord*> in_set =
        CampaignPointsInSet(records, c->study.search.uncertain);
    if (!in_set.empty()) c->campaign_largest_in_set = in_set.front()->peak_wheel_momentum;
    for (std::size_t i = 0; i < in_set.size() && i < kCampaignWarmStarts; ++i) {
      c->warm_starts.push_back(in_set[i]->parameters);
    }
    p->cases_in_search_set = static_cast<long>(in_set.size());
  }
  return records;
}

std::vector<EvidenceRecord> SearchRecords(const std::vector<json>& lines, const std::string& source) {
  std::vector<EvidenceRecord> records;
  for (const json& line : lines) records.push_back(feasibility::FromSearchEvaluation(line, source));
  return records;
}

std::vector<EvidenceRecord> Absorb(const search::CheckedWorstCase& w, PartOutcome* p,
                                   Composition* c) {
  std::vector<EvidenceRecord> records = SearchRecords(report::EvaluationLines(w), p->name);
  p->campaign_largest_in_set = c->campaign_largest_in_set;
  p->quality = feasibility::SearchQuality(w.Reported(), w.found, c->campaign_largest_in_set,
                                          records, p->name);
  return records;
}

std::vector<EvidenceRecord> Absorb(const search::SizingResult& z, PartOutcome* p, Composition* c) {
  std::vector<EvidenceRecord> records = SearchRecords(report::EvaluationLines(z), p->name);
  p->campaign_largest_in_set = c->campaign_largest_in_set;
  p->quality =
      feasibility::SearchQuality(z.worst, z.worst, c->campaign_largest_in_set, records, p->name);
  return records;
}

/// The sensitivity part's runs keep only its outputs: counted, not evidence. Its total indices of
/// the peak demanded wheel momentum (else of its first output, when a study's sensitivity section
/// leaves the demand out) rank the study's drivers.
std::vector<EvidenceRecord> Absorb(const analysis::SensitivityResult& r, PartOutcome* p,
                                   Composition* c) {
  c->out->sensitivity_simulations = r.simulations;
  const auto demand = std::find_if(r.outputs.begin(), r.outputs.end(), [](const auto& o) {
    return o.output == scenario::ToString(scenario::RunQuantity::kPeakWheelMomentum);
  });
  const auto ranked = demand != r.outputs.end() ? demand : r.outputs.begin();
  if (ranked != r.outputs.end() && ranked->defined) {
    const analysis::OutputSensitivity& o = *ranked;
    for (std::size_t j = 0; j < r.inputs.size(); ++j) {
      c->out->drivers.push_back({r.inputs[j], o.total[j].value, o.first[j].value});
    }
  } else {
    const std::string name = ranked != r.outputs.end() ? ranked->output : std::string("none");
    p->quality.Low("the ranked output (" + name + ") did not vary: no drivers");
  }
  for (const analysis::OutputSensitivity& o : r.outputs) {
    if (o.non_finite > 0) {
      p->quality.Low(std::to_string(o.non_finite) + " runs without a value of " + o.output +
                     " (numerical failures) took its largest value");
    }
  }
  return {};
}

/// The boundary's runs are not evidence (feasibility/evidence.h): counted only.
std::vector<EvidenceRecord> Absorb(const boundary::BoundaryRun& run, PartOutcome* p,
                                   Composition* c) {
  c->out->boundary_simulations = run.simulations;
  c->out->boundary = feasibility::SummariseBoundary(run, c->study.boundary);
  p->quality = feasibility::BoundaryQuality(run, {}, p->name);
  return {};
}

template <class Outcome>
std::vector<EvidenceRecord> Absorb(const Outcome&, PartOutcome*, Composition*) {
  throw InternalError("a feasibility part of a kind that cannot be one");
}

/// Simulations of a part: the boundary's, the sizing's own count (it re-simulates), else one per
/// record.
long Simulations(const search::SizingResult& z, const std::vector<EvidenceRecord>&) { return z.simulations; }
long Simulations(const boundary::BoundaryRun& run, const std::vector<EvidenceRecord>&) { return run.simulations; }
long Simulations(const analysis::SensitivityResult& r, const std::vector<EvidenceRecord>&) {
  return r.simulations;
}
template <class Outcome>
long Simulations(const Outcome&, const std::vector<EvidenceRecord>& records) {
  return static_cast<long>(records.size());
}

/// Runs one part into its folder and adds its records to the evidence.
void RunPart(const study::FeasibilityPart& part, const RunContext& context, Composition* c,
             PartOutcome* p) {
  const study::Study& s = c->study;
  json doc = study::PartStudyJson(s, part.name, part.kind, part.lift_limits);
  // Search ≥ sampling: the searches start from the campaign's worst points over their set.
  if ((part.kind == "worstcase" || part.kind == "sizing") && !c->warm_starts.empty()) {
    json& starts = doc["search"]["warm_starts"];  // the study's own first, if any
    if (!starts.is_array()) starts = json::array();
    for (const json& w : c->warm_starts) starts.push_back(w);
    p->warm_starts_from_campaign = static_cast<long>(c->warm_starts.size());
  }
  const study::Study sub = study::LoadStudyFromJson(doc, s.file);
  const std::string dir = (fs::path(context.directory) / part.name).string();
  // A part's folder is written afresh, so a link planted at its name is replaced by a real folder
  // (core/safe_file.h: nothing inside an output folder is followed); the link's target is left.
  if (fs::is_symlink(fs::symlink_status(dir))) fs::remove(dir);
  fs::create_directories(dir);
  fs::remove(fs::path(dir) / "report.json");  // a stale one must not pass for this run's

  RunContext pc = context;
  pc.directory = dir;
  pc.label = sub.name;
  pc.progress = ProgressPrinter(sub.name, context.quiet);
  // A part resumes from its own journal; a part the killed run had not reached starts afresh.
  pc.resume = context.resume && (HasRestartJournal(dir) ||
                                 fs::exists(fs::path(dir) / analysis::kStudyCopyFile));
  pc.study_text = sub.resolved.dump();
  pc.threads = study::InfoOf(sub.kind).threaded ? context.threads : 1;
  report::OutputTarget target{dir, study::ToString(sub.kind), sub.name, sub.resolved, {}};
  target.provenance.start = std::chrono::system_clock::now();
  target.provenance.study_file = s.file;
  target.provenance.seed = sub.seed;
  target.provenance.threads = pc.threads;

  std::visit(
      [&](const auto& job) {
        report::Written written;
        const auto outcome = RunAndWrite(job, target, pc, &written);
        if (!Complete(outcome)) throw std::runtime_error("the part stopped before its last case");
        WriteHumanReport(dir, pc.quiet);
        if (ExitCode(outcome) != kExitSuccess) {
          // A negative finding (a sizing whose wheel is not verified): its report holds the numbers.
          p->message = "the part exited with " + std::to_string(ExitCode(outcome)) +
                       " (a negative finding; see its report.json)";
        }
        p->files = written.result.value("files", json::object());
        p->summary = report::PartSummary(part.kind, written.result);
        const std::vector<EvidenceRecord> records = Absorb(outcome, p, c);
        c->out->simulations += Simulations(outcome, records);
        c->out->evidence.insert(c->out->evidence.end(), records.begin(), records.end());
        p->evidence_records = static_cast<long>(records.size());
      },
      sub.Job());
}

}  // namespace

feasibility::FeasibilityOutcome Run(const study::FeasibilityJob& job, const RunContext& context) {
  const study::Study& s = *job.study;
  feasibility::FeasibilityOutcome out;
  Composition c{s, s.simulation.plant.limits.envelope == dynamics::WheelEnvelope::kBox, &out,
                json::array(), std::nullopt};
  const std::vector<study::FeasibilityPart> list = study::FeasibilityParts(s);
  int index = 0;
  for (const study::FeasibilityPart& part : list) {
    ++index;
    PartOutcome p;
    p.name = part.name;
    p.kind = part.kind;
    p.description = part.description;
    const std::string missing = study::MissingSection(s, part);
    if (!part.enabled || !missing.empty()) {
      p.status = feasibility::PartStatus::kSkipped;
      p.message = !part.enabled ? "disabled in /feasibility/parts"
                                : "the study has no " + missing + " section";
      out.parts.push_back(p);
      continue;
    }
    engine::Note(context.progress, "part " + std::to_string(index) + "/" +
                                       std::to_string(list.size()) + " " + part.name + " (" +
                                       part.kind + ")");
    const auto start = std::chrono::steady_clock::now();
    try {
      RunPart(part, context, &c, &p);
      p.status = feasibility::PartStatus::kRan;
    } catch (const std::exception& e) {
      // A part that fails is recorded; the requirements it would have fed stay unobserved
      // (not_evaluated → infeasible), so a failure never passes for a pass.
      p.status = feasibility::PartStatus::kFailed;
      p.message = e.what();
      p.quality.Low(std::string("the part failed: ") + e.what());
      std::cerr << s.name << ": part " << part.name << " failed: " << e.what() << "\n";
    }
    p.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.parts.push_back(p);
  }
  // What a remedy that narrows the mission is compared with.
  const search::UncertainSet* set = s.resolved.contains("search") ? &s.search.uncertain : nullptr;
  out.spin_max_deg_s =
      feasibility::LargestValue("debris_spin_deg_s", set, s.campaign, s.simulation);
  out.misalignment_max_mm =
      feasibility::LargestValue("misalignment_mm", set, s.campaign, s.simulation);
  feasibility::Conclude(s.simulation, s.feasibility, s.search.sizing.margin,
                        s.assumed_misalignment_follows_true, &out);
  return out;
}

}  // namespace tumbledock::app
