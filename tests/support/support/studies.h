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
