#include "app/run_job.h"

#include <filesystem>
#include <sstream>

#include "app/commands.h"
#include "app/evaluation_journal.h"
#include "app/restart_journal.h"
#include "scenario/case_parameters.h"
#include "scenario/run_quantity.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One line on stderr per kind once its outputs are written (nothing with --quiet).

std::string Summary(const study::SimulationJob&, const scenario::SimulationRun& run, const json&) {
  const sim::RunMetrics& m = run.metrics;
  std::ostringstream o;
  o << sim::ToString(m.status)
    << (m.captured ? ", captured at t = " + std::to_string(m.capture_time) + " s" : std::string(""))
    << ", peak wheel momentum " << m.peak_wheel_momentum << " N·m·s"
    << (m.saturated ? " (saturated)" : "");
  return o.str();
}

std::string Summary(const study::CampaignJob&, const analysis::CampaignRun& run, const json& r) {
  const json& f = r["summary"]["feasible_fraction"];
  const json& q = r["summary"]["peak_wheel_momentum"]["quantiles"];
  const json& rate = r["campaign"]["cases_per_second"];
  std::ostringstream o;
  o << run.finished << " cases (" << run.resumed << " resumed, " << run.ran << " run in "
    << run.wall_time << " s";
  if (rate.is_number()) o << ", " << rate.get<double>() << " cases/s";
  o << "), feasible " << f["estimate"].get<double>() << " ["
    << f["lower_95"].get<double>() << ", " << f["upper_95"].get<double>() << "]";
  if (q.contains("p50")) {
    o << ", peak wheel momentum median " << q["p50"].get<double>() << " max "
      << q["p100"].get<double>() << " N·m·s";
  }
  return o.str();
}

std::string Summary(const study::WorstCaseJob&, const search::CheckedWorstCase& c, const json&) {
  const search::WorstCaseResult& reported = c.Reported();
  const search::WorstCaseResult& w = c.found;
  std::ostringstream o;
  o << "worst peak demanded wheel momentum " << reported.peak_demanded_wheel_momentum << " N·m·s"
    << (reported.saturated ? " (saturates)" : "") << " after " << w.evaluations
    << " evaluations in " << w.search.wall_time << " s; independent check ("
    << c.check.search.evaluations << " evaluations): "
    << (c.check.counterexample ? "found a worse point, reported" : "no worse point");
  if (w.random_worst) {
    o << "; random sampling of the same size: " << w.random_worst->peak_demanded_wheel_momentum;
  }
  return o.str();
}

std::string Summary(const study::DesignJob&, const search::DesignResult& d, const json&) {
  std::ostringstream o;
  o << "best design (";
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    o << (i > 0 ? ", " : "") << d.variables[i].name << " " << d.best.values[i];
  }
  o << "): worst-case peak " << d.best.worst.peak_demanded_wheel_momentum << " N·m·s, ";
  if (d.best.CapturedInTime()) {
    o << "all " << d.best.cases << " cases capture within the time limit";
  } else {
    o << d.best.missed << " of " << d.best.cases << " cases MISS the time limit";
  }
  o << "; independent check: "
    << (d.check && d.check->counterexample ? "found a worse point, reported" : "no worse point");
  if (d.baseline) {
    o << "; the study's own weights: worst-case peak "
      << d.baseline->worst.peak_demanded_wheel_momentum << " N·m·s, "
      << (d.baseline->CapturedInTime()
              ? std::string("every case captures")
              : std::to_string(d.baseline->missed) + " of " +
                    std::to_string(d.baseline->cases) + " cases miss");
  }
  o
    << "; " << d.simulations << " simulations in " << d.wall_time << " s";
  return o.str();
}

std::string Summary(const study::SizingJob&, const search::SizingResult& z, const json&) {
  std::ostringstream o;
  o << "required H_max " << z.required_wheel_momentum << " N·m·s (lower bound " << z.lower_bound
    << "), recommended " << z.recommended_wheel_momentum << " N·m·s and "
    << z.recommended_wheel_torque << " N·m; verification "
    << (z.verified ? "no saturation" : "FAILED (saturates)")
    << (z.worst_case_captures ? ", worst case captures"
                              : ", worst case does NOT capture within the time limit whatever "
                                "the wheel")
    << "; " << z.simulations << " simulations in " << z.wall_time << " s";
  return o.str();
}

std::string Summary(const boundary::BoundaryJob&, const boundary::BoundaryRun& run, const json& r) {
  std::ostringstream o;
  const json& fit = r["fit"];
  o << run.simulations << " simulations in " << run.wall_time << " s";
  if (fit["status"] == "fitted") {
    o << "; fit rms " << fit["rms_residual"].get<double>() << " deg/s, max "
      << fit["max_residual"] << ", cv_rms " << fit["cv_rms"];
  }
  o << "; verification " << r["verification"]["correct_fraction"];
  return o.str();
}

std::string Summary(const study::FeasibilityJob&, const feasibility::FeasibilityOutcome& o,
                    const json&) {
  return std::string("verdict ") + feasibility::ToString(o.assessment.verdict) +
         (o.LowConfidence() ? " (low confidence)" : "") + " (" + o.assessment.reason + ")";
}

std::string Summary(const study::ReliabilityJob& job, const analysis::ReliabilityResult& r,
                    const json&) {
  std::ostringstream o;
  o << "P(" << scenario::ToString(job.reliability.quantity) << " > " << r.threshold << ") = "
    << r.probability << " (CV " << r.coefficient_of_variation << ", " << r.levels.size()
    << " levels, " << r.simulations << " simulations)"
    << (r.reached_threshold ? "" : " — an UPPER BOUND: the levels stopped before the threshold");
  if (r.crude) {
    o << "; crude Monte Carlo of the same cost: " << r.crude->failures << " of " << r.crude->samples
      << " (95 % interval [" << r.crude->interval.lower << ", " << r.crude->interval.upper << "])";
  }
  if (r.variance_reduction) o << "; variance reduction " << *r.variance_reduction;
  return o.str();
}

std::string Summary(const study::SensitivityJob&, const analysis::SensitivityResult& r,
                    const json& written) {
  std::ostringstream o;
  o << r.simulations << " simulations in " << r.wall_time << " s";
  for (const json& d : written.value("drivers", json::array())) {
    o << "; " << d["output"].get<std::string>() << " driven by " << d["input"].get<std::string>()
      << " (S_T " << d["total"].get<double>() << ")";
  }
  return o.str();
}

/// The study's search settings, every inner search consulting and feeding the restart journal.
search::WorstCaseSettings SearchSettings(const study::SearchJob& job, RestartJournal* restart) {
  search::WorstCaseSettings s = job.Settings();
  s.cache = &restart->cache();
  return s;
}

void NoteResumed(const RunContext& c, const RestartJournal& restart) {
  if (c.resume) {
    engine::Note(c.progress, "resuming: " + std::to_string(restart.Loaded()) + " answers in " +
                                 kRestartFile + (restart.Dropped() > 0
                                                     ? " (" + std::to_string(restart.Dropped()) +
                                                           " torn line(s) dropped)"
                                                     : std::string()));
  }
}

void NoteReplayed(const RunContext& c, RestartJournal& restart) {
  if (!c.resume) return;
  // Hits count a point a search asks for twice too (answered once, as a fresh run does).
  engine::Note(c.progress, std::to_string(restart.cache().Hits()) +
                               " evaluations replayed from " + kRestartFile + ", not simulated");
}

}  // namespace

scenario::SimulationRun Run(const study::SimulationJob& job, const RunContext& c) {
  const double duration = job.simulation.settings.duration;
  sim::TrajectoryObserver progress;
  if (c.progress) {
    progress = [&](const sim::TrajectorySample& sample) {
      std::ostringstream detail;
      detail << "grip distance " << sample.points.r_pts_O.norm() << " m";
      c.progress(engine::ProgressEvent{"s", sample.t, duration, 0, detail.str(), ""});
    };
  }
  return scenario::RunSimulation(job.simulation, progress);
}

analysis::CampaignRun Run(const study::CampaignJob& job, const RunContext& c) {
  const analysis::CaseSampler sampler(job.campaign);
  analysis::CampaignOptions o;
  o.directory = c.directory;
  o.threads = c.threads;
  o.resume = c.resume;
  o.study_text = c.study_text;
  o.progress = c.progress;
  o.stop_after = c.stop_after;
  const auto run_case = [&job](const scenario::CaseParameters& parameters) {
    return scenario::RunCaseAt(job.simulation, parameters, job.assumed_misalignment_follows_true);
  };
  analysis::CampaignRun run = analysis::RunCampaign(sampler, run_case, o);
  if (!run.complete) {
    std::cerr << c.label << ": stopped with " << run.finished << " of " << job.campaign.cases
              << " cases in " << (fs::path(c.directory) / analysis::kJournalFile).string()
              << "; continue with --resume\n";
  }
  return run;
}

search::CheckedWorstCase Run(const study::WorstCaseJob& job, const RunContext& c) {
  RestartJournal restart(c.directory, c.study_text, c.resume);
  NoteResumed(c, restart);
  const search::WorstCaseSettings settings = SearchSettings(job, &restart);
  search::CheckedWorstCase out;
  {
    EvaluationJournal journal(c.directory, c.progress);
    out.found = search::FindWorstCase(job.simulation, job.search.uncertain, settings, job.seed,
                                      c.threads, journal.Observer());
    journal.ThrowIfFailed();
  }
  engine::Note(c.progress, "independent check of the worst case ...");
  out.check = search::CheckWorstCase(job.simulation, job.search.uncertain, settings, out.found,
                                     job.seed, c.threads);
  NoteReplayed(c, restart);
  return out;
}

search::DesignResult Run(const study::DesignJob& job, const RunContext& c) {
  RestartJournal restart(c.directory, c.study_text, c.resume);
  NoteResumed(c, restart);
  EvaluationJournal journal(c.directory, c.progress);
  search::DesignResult r = search::OptimiseDesign(job.simulation, job.search.uncertain,
                                                  job.search.design, SearchSettings(job, &restart),
                                                  job.seed, c.threads, journal.Observer());
  journal.ThrowIfFailed();
  NoteReplayed(c, restart);
  return r;
}

search::SizingResult Run(const study::SizingJob& job, const RunContext& c) {
  RestartJournal restart(c.directory, c.study_text, c.resume);
  NoteResumed(c, restart);
  EvaluationJournal journal(c.directory, c.progress);
  search::SizingResult r = search::SizeWheel(job.simulation, job.search.uncertain, job.search.sizing,
                                             SearchSettings(job, &restart), job.seed, c.threads,
                                             journal.Observer());
  journal.ThrowIfFailed();
  NoteReplayed(c, restart);
  return r;
}

boundary::BoundaryRun Run(const boundary::BoundaryJob& given, const RunContext& c) {
  RestartJournal restart(c.directory, c.study_text, c.resume);
  NoteResumed(c, restart);
  boundary::BoundaryJob job = given;
  job.cache = &restart.cache();
  boundary::BoundaryOptions o;
  o.threads = c.threads;
  o.progress = c.progress;
  engine::Note(c.progress, std::to_string(job.boundary.points) + " boundary points on " +
                               std::to_string(o.threads) + " thread(s), then the fit and " +
                               std::to_string(2 * job.boundary.verification.points) +
                               " verification runs");
  boundary::BoundaryRun run = boundary::RunBoundaryStudy(job, o);
  NoteReplayed(c, restart);
  return run;
}

int RunJob(const study::StudyJob& job, const report::OutputTarget& target,
           const RunContext& context) {
  return std::visit(
      [&](const auto& kind_job) {
        report::Written written;
        const auto outcome = RunAndWrite(kind_job, target, context, &written);
        if (!Complete(outcome)) return kExitFailure;
        if (!context.quiet) {
          std::cerr << context.label << ": " << Summary(kind_job, outcome, written.result)
                    << "\nwrote " << (fs::path(target.directory) / "report.json").string() << "\n";
        }
        return ExitCode(outcome);
      },
      job);
}

}  // namespace tumbledock::app
