// The nominal docking in the same benchmark program as the Riccati solvers, so that its times
// can be set against SLICOT sb02md measured in the same run:
//  * BM_NominalDockingRun600s: one whole run (600 s, 6000 control steps at 10 Hz, RK4 and the
//    controller's prediction included); wheels unlimited and capture not ending the run, so
//    every run does exactly 6000 steps. Target: less than 1000 sb02md solves.
//  * BM_*NominalInstances: the CARE instances that run actually solves (A(x), the design B,
//    Q, R every 10 s along its trajectory), by SolveCare (the fast path) and by sb02md.
#include <benchmark/benchmark.h>

#include <vector>

#include <nlohmann/json.hpp>

#include "control/sdre_controller.h"
#include "riccati/care.h"
#include "sim/simulation.h"
#include "slicot_oracle.h"
#include "study/study.h"

namespace {

using namespace tumbledock;

study::Study NominalStudy() {
  const nlohmann::json document = nlohmann::json::parse(R"({
    "schema_version": 1, "kind": "simulation", "name": "bench-nominal",
    "control": {"mode": "sdre", "rate_hz": 10},
    "simulation": {"duration_s": 600, "stop_at_capture": false}
  })");
  return study::LoadStudyFromJson(document, "bench");
}

void BM_NominalDockingRun600s(benchmark::State& state) {
  const study::Study s = NominalStudy();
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

struct SdreInstance {
  Eigen::Matrix<double, 12, 12> A, Q;
  Eigen::Matrix<double, 12, 6> B;
  Eigen::Matrix<double, 6, 6> R;
};

/// The SDRE problems of the nominal run at t = 0, 10, ..., 590 s.
const std::vector<SdreInstance>& NominalInstances() {
  static const std::vector<SdreInstance> instances = [] {
    const study::Study s = NominalStudy();
    const dynamics::Plant plant(s.simulation.plant);
    const control::SdreController controller(s.simulation.plant, s.simulation.control.sdre);
    std::vector<SdreInstance> v;
    const sim::TrajectoryObserver observer = [&](const sim::TrajectorySample& sample) {
      if (static_cast<long>(sample.t * 10.0 + 0.5) % 100 != 0) return;
      const control::SdcModel model = controller.Factorise(sample.t, sample.state);
      v.push_back({model.A, controller.settings().Q, controller.DesignInputMatrix(model),
                   controller.settings().R});
    };
    sim::Simulate(plant, study::InitialPlantState(s.simulation, plant),
                  study::MakeControlLaw(s.simulation, plant), s.simulation.settings, observer);
    return v;
  }();
  return instances;
}

void BM_SolveCareNominalInstances(benchmark::State& state) {
  const std::vector<SdreInstance>& instances = NominalInstances();
  std::size_t i = 0;
  int failures = 0;
  int split = 0;
  for (auto _ : state) {
    const SdreInstance& c = instances[i];
    const riccati::CareResult<12> r = riccati::SolveCare<12, 6>(c.A, c.B, c.Q, c.R);
    benchmark::DoNotOptimize(r.P.data());
    failures += r.ok() ? 0 : 1;
    split += r.method == riccati::CareMethod::kBlockSplit ? 1 : 0;
    i = (i + 1) % instances.size();
  }
  state.counters["failures"] = failures;
  state.counters["block_split_fraction"] =
      benchmark::Counter(split, benchmark::Counter::kAvgIterations);
  state.counters["instances"] = static_cast<double>(instances.size());
}
BENCHMARK(BM_SolveCareNominalInstances);

void BM_Sb02mdNominalInstances(benchmark::State& state) {
  const std::vector<SdreInstance>& instances = NominalInstances();
  std::vector<Eigen::MatrixXd> A, B, Q, R;
  for (const SdreInstance& c : instances) {
    A.emplace_back(c.A);
    B.emplace_back(c.B);
    Q.emplace_back(c.Q);
    R.emplace_back(c.R);
  }
  riccati::testing::SlicotCare slicot(12, 6);
  std::size_t i = 0;
  int failures = 0;
  for (auto _ : state) {
    const riccati::testing::SlicotResult& r = slicot.SolveSb02md(A[i], B[i], Q[i], R[i]);
    benchmark::DoNotOptimize(r.X.data());
    failures += r.ok() ? 0 : 1;
    i = (i + 1) % instances.size();
  }
  state.counters["failures"] = failures;
}
BENCHMARK(BM_Sb02mdNominalInstances);

}  // namespace
