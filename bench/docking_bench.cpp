// One whole nominal docking run (600 s, 6000 control steps at 10 Hz, RK4 included), in the same
// benchmark program as the Riccati solvers so that its time can be set against 1000 sb02md
// solves measured in the same run. Wheels unlimited and capture not ending the run, so every
// run does exactly 6000 steps.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"
#include "study/study.h"

namespace {

using namespace tumbledock;

void BM_NominalDockingRun600s(benchmark::State& state) {
  const nlohmann::json document = nlohmann::json::parse(R"({
    "schema_version": 1, "kind": "simulation", "name": "bench-nominal",
    "control": {"mode": "sdre", "rate_hz": 10},
    "simulation": {"duration_s": 600, "stop_at_capture": false}
  })");
  const study::Study s = study::LoadStudyFromJson(document, "bench");
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState initial = study::InitialPlantState(s.simulation, plant);
  const sim::ControlLaw law = study::MakeControlLaw(s.simulation, plant);
  for (auto _ : state) {
    const sim::RunMetrics m = sim::Simulate(plant, initial, law, s.simulation.settings);
    benchmark::DoNotOptimize(m.peak_wheel_momentum);
    state.counters["control_steps"] = m.control_steps;
  }
}
BENCHMARK(BM_NominalDockingRun600s)->Unit(benchmark::kMillisecond);

}  // namespace
