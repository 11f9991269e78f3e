#pragma once
/// The typed job of a study: what its kind runs, bound from the study's sections
/// (Study::Job()). The application runs one with std::visit (app/run_job.h). A new kind is one
/// alternative here, one row of study/study_kinds.h, one Run overload in app/ and one output
/// writer in report/ (docs/architecture.md).
#include <cstdint>
#include <variant>

#include "analysis/sampling.h"
#include "boundary/boundary_settings.h"
#include "scenario/simulation_spec.h"
#include "search/search_settings.h"
#include "search/worst_case.h"
#include "study/probabilistic_spec.h"

namespace tumbledock::study {

struct Study;

/// Kind simulation: one docking run with its trajectory.
struct SimulationJob {
  scenario::SimulationSpec simulation;
};

/// Kinds montecarlo and sweep: the cases of a design, each a simulation.
struct CampaignJob {
  scenario::SimulationSpec simulation;
  analysis::CampaignDesign campaign;
  /// No control/sdre/assumed_misalignment given: each case's controller believes its true one.
  bool assumed_misalignment_follows_true = true;
};

/// What the search kinds share: the base simulation, the uncertain set and the search settings.
struct SearchJob {
  std::uint64_t seed = 1;
  scenario::SimulationSpec simulation;
  search::SearchSpec search;
  bool assumed_misalignment_follows_true = true;
  /// The worst-case search's settings (optimiser, runaway cap, warm starts).
  search::WorstCaseSettings Settings() const;
};
/// Kind worstcase: the NLopt worst case and its independent check.
struct WorstCaseJob : SearchJob {};
/// Kind design: the weights R that make the worst case least bad.
struct DesignJob : SearchJob {};
/// Kind sizing: the wheel the worst case needs.
struct SizingJob : SearchJob {};

/// What the probabilistic kinds share: the base simulation and the uncertainty (the campaign's
/// parameter distributions).
struct ProbabilisticJob {
  std::uint64_t seed = 1;
  scenario::SimulationSpec simulation;
  std::vector<analysis::ParameterDistribution> uncertainty;
  bool assumed_misalignment_follows_true = true;
};
/// Kind reliability: P(quantity > threshold) by subset simulation, with a crude comparison.
struct ReliabilityJob : ProbabilisticJob {
  ReliabilitySpec reliability;
};
/// Kind sensitivity: Sobol' indices of run quantities.
struct SensitivityJob : ProbabilisticJob {
  SensitivitySpec sensitivity;
};

/// Kind feasibility: its parts are studies of their own kinds, bound from its sections when they
/// run (study/feasibility_parts.h), so its job is the study itself.
struct FeasibilityJob {
  const Study* study = nullptr;
};

/// One alternative per kind (boundary::BoundaryJob: kind boundary).
using StudyJob = std::variant<SimulationJob, CampaignJob, WorstCaseJob, DesignJob, SizingJob,
                              boundary::BoundaryJob, FeasibilityJob, ReliabilityJob,
                              SensitivityJob>;

}  // namespace tumbledock::study
