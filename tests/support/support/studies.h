#pragma once
/// Small study builders for the tests that go through a study file's settings: the paper's
/// nominal simulation study as a document a test edits (one key per change it makes), and the
/// runs of a loaded spec with scenario's own law, as the tool runs them.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/simulation_spec.h"
#include "sim/simulation.h"
#include "study/study.h"

namespace tumbledock::test_support {

/// The paper's nominal docking as a simulation study: spherical debris (1.1 kg·m²) spinning
/// [10, −10, 20] deg/s, 2 mm misalignment along [1, 1, 1], the SDRE at 10 Hz with the paper's
/// weights (Q = I12, R̃ = 150, R_F = 100), 600 s sampled every 1 s; everything else the study
/// defaults (MODEL.md's).
nlohmann::json NominalSimulationStudy(const std::string& name = "test-nominal");

/// A feasibility study that runs in seconds: a close start, 185 s runs, a 6-case LHS campaign over
/// spin 3–14 deg/s and misalignment 0–6 mm, boundary and sizing parts off; with `with_search` a
/// 16-evaluation DIRECT_L worst case over the same set. Some cases capture, others do not.
nlohmann::json SmallFeasibilityStudy(bool with_search);

/// A montecarlo study of `cases` short runs (`duration_s`, output every 10 s) over spin 0–25 deg/s
/// and misalignment 0–4 mm with a 1 N·m·s wheel: some saturate, others converge.
nlohmann::json SmallCampaignStudy(const std::string& name, long cases, double duration_s = 200);

/// A study of a search kind (worstcase, sizing, design, boundary: the caller adds its section)
/// over spin 2–20 deg/s in any direction and misalignment 0–4 mm, 150 s runs; every parallel
/// phase in a few evaluations: 9 screening points, DIRECT_L 8, 3 BOBYQA polishes × 5, the random
/// comparison.
nlohmann::json SmallSearchStudy(const std::string& kind, const std::string& name);

/// A boundary over misalignment 0–4 mm (4 points) of the spin where the worst direction
/// saturates the wheel, a physical-model fit and 3 verification points.
nlohmann::json SmallBoundaryStudy(const std::string& name);

/// The document read as a study built in memory (schema and semantic checks included).
study::Study LoadTestStudy(const nlohmann::json& document);

/// A run's metrics and every trajectory sample its observer saw.
struct RecordedRun {
  sim::RunMetrics metrics;
  std::vector<sim::TrajectorySample> samples;
};

/// One run of the spec: its initial state and scenario::MakeControlLaw's law.
sim::RunMetrics RunSpec(const scenario::SimulationSpec& spec);
RecordedRun RecordSpec(const scenario::SimulationSpec& spec);

/// RecordSpec of the document's simulation.
RecordedRun RecordStudy(const nlohmann::json& document);

}  // namespace tumbledock::test_support
