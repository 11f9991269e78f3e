#include "app/run_estimate.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <variant>

#include "app/run_job.h"
#include "boundary/boundary_study.h"
#include "feasibility/feasibility_outcome.h"
#include "search/design.h"
#include "search/sizing.h"
#include "search/worst_case_check.h"
#include "study/feasibility_parts.h"
#include "study/study_job.h"

namespace tumbledock::app {
namespace {

/// `simulations` runs of `base`, each to its full duration.
RunEstimate Runs(const scenario::SimulationSpec& base, double simulations) {
  const sim::SimulationSettings& t = base.settings;
  return {simulations, simulations * t.duration / t.control_period, 0.0};
}

/// Each search records its evaluations twice: evaluations.jsonl and the restart journal.
RunEstimate Searched(const scenario::SimulationSpec& base, long simulations) {
  RunEstimate e = Runs(base, static_cast<double>(simulations));
  e.output_bytes = e.simulations * (kEvaluationRecordBytes + kRestartRecordBytes);
  return e;
}

RunEstimate Estimate(const study::SimulationJob& job) {
  RunEstimate e = Runs(job.simulation, 1.0);
  const sim::SimulationSettings& t = job.simulation.settings;
  e.output_bytes = (t.duration / t.output_step + 1.0) * kTrajectoryRowBytes;
  return e;
}

RunEstimate Estimate(const study::CampaignJob& job) {
  RunEstimate e = Runs(job.simulation, static_cast<double>(job.campaign.cases));
  e.output_bytes = e.simulations * kCaseRecordBytes;
  return e;
}

RunEstimate Estimate(const study::WorstCaseJob& job) {
  return Searched(job.simulation, search::CheckedWorstCaseCeiling(job.simulation, job.search.uncertain,
                                                                  job.Settings()));
}

RunEstimate Estimate(const study::DesignJob& job) {
  return Searched(job.simulation,
                  search::DesignSimulationCeiling(job.simulation, job.search.uncertain,
                                                  job.search.design, job.Settings()));
}

RunEstimate Estimate(const study::SizingJob& job) {
  return Searched(job.simulation,
                  search::SizingSimulationCeiling(job.simulation, job.search.uncertain,
                                                  job.search.sizing, job.Settings()));
}

RunEstimate Estimate(const boundary::BoundaryJob& job) {
  RunEstimate e = Searched(job.simulation, boundary::BoundarySimulationCeiling(job));
  e.boundary = true;
  return e;
}

/// Subset simulation: samples_per_level × max_levels, and the crude comparison of the same cost.
RunEstimate Estimate(const study::ReliabilityJob& job) {
  const analysis::ReliabilitySettings& r = job.reliability.settings;
  const double subset = static_cast<double>(r.samples_per_level) * r.max_levels;
  return Runs(job.simulation, r.crude_comparison ? 2.0 * subset : subset);
}

/// The Sobol' design: N·(D + 2) points.
RunEstimate Estimate(const study::SensitivityJob& job) {
  double dims = 0.0;
  for (const analysis::ParameterDistribution& p : job.uncertainty) dims += p.Dimensions();
  return Runs(job.simulation,
              static_cast<double>(job.sensitivity.settings.base_samples) * (dims + 2.0));
}

RunEstimate EstimateJob(const study::Study& s);

/// A feasibility study's parts (study/feasibility_parts.h), each estimated as the study it runs
/// (with its own figures), every run also an evidence record; the searches also start from the
/// campaign's worst cases (app/run_feasibility.cpp); then the conclusion's re-simulations.
RunEstimate Estimate(const study::FeasibilityJob& job) {
  const study::Study& s = *job.study;
  RunEstimate total;
  for (const study::FeasibilityPart& part : study::FeasibilityParts(s)) {
    if (!part.enabled || !study::MissingSection(s, part).empty()) continue;
    const study::Study sub = study::LoadStudyFromJson(
        study::PartStudyJson(s, part.name, part.kind, part.lift_limits), s.file);
    RunEstimate e = EstimateJob(sub);
    if (part.kind == "worstcase" || part.kind == "sizing") {
      e += Runs(sub.simulation, static_cast<double>(kCampaignWarmStarts));
    }
    e.output_bytes += e.simulations * kEvidenceRecordBytes;
    total += e;
  }
  total += Runs(s.simulation, static_cast<double>(feasibility::kConclusionSimulations));
  return total;
}

RunEstimate EstimateJob(const study::Study& s) {
  RunEstimate e = std::visit([](const auto& job) { return Estimate(job); }, s.Job());
  if (s.kind != study::StudyKind::kFeasibility) e.output_bytes += kFiguresBytes;
  return e;
}

/// "1.7 min", "42 s", "3.1 h", "2.0 d".
std::string ShowDuration(double seconds) {
  std::ostringstream out;
  if (seconds < 90.0) {
    out << std::fixed << std::setprecision(seconds < 10.0 ? 1 : 0) << seconds << " s";
  } else if (seconds < 90.0 * 60.0) {
    out << std::fixed << std::setprecision(1) << seconds / 60.0 << " min";
  } else if (seconds < 48.0 * 3600.0) {
    out << std::fixed << std::setprecision(1) << seconds / 3600.0 << " h";
  } else {
    out << std::fixed << std::setprecision(1) << seconds / 86400.0 << " d";
  }
  return out.str();
}

/// "768", "19,188", "1.2e+07": exact while a reader can still count the digits.
std::string ShowCount(double count) {
  std::ostringstream out;
  if (count < 1e6) {
    const long n = std::lround(count);
    if (n >= 1000) out << n / 1000 << "," << std::setw(3) << std::setfill('0') << n % 1000;
    else out << n;
  } else {
    out << std::setprecision(2) << count;
  }
  return out.str();
}

std::string ShowBytes(double bytes) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  if (bytes < 1e6) {
    out << bytes / 1e3 << " kB";
  } else if (bytes < 1e9) {
    out << bytes / 1e6 << " MB";
  } else {
    out << bytes / 1e9 << " GB";
  }
  return out.str();
}

}  // namespace

double RunEstimate::TimeCeiling(int threads) const {
  return control_steps * kSecondsPerControlStep / std::max(1, threads);
}

RunEstimate& RunEstimate::operator+=(const RunEstimate& other) {
  simulations += other.simulations;
  control_steps += other.control_steps;
  output_bytes += other.output_bytes;
  boundary = boundary || other.boundary;
  return *this;
}

RunEstimate EstimateRun(const study::Study& s) { return EstimateJob(s); }

std::string Describe(const RunEstimate& e, int threads, int ranks) {
  threads = std::max(1, threads);
  ranks = std::max(1, ranks);
  std::ostringstream out;
  out << "at most " << ShowCount(e.simulations)
      << (e.simulations == 1.0 ? " simulation (" : " simulations (")
      << ShowCount(e.control_steps) << " control steps): at most "
      << ShowDuration(e.TimeCeiling(threads * ranks)) << " on ";
  if (ranks > 1) out << ranks << " ranks x ";
  out << threads << (threads == 1 ? " thread" : " threads") << "; about "
      << ShowBytes(e.output_bytes) << " written";
  if (e.boundary) out << " (root searches stop far earlier: the committed boundaries spent 4-7 % of this)";
  return out.str();
}

}  // namespace tumbledock::app
