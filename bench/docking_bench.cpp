// The nominal docking in the same benchmark program as the Riccati solvers, so that its times
// can be set against SLICOT sb02md measured in the same run:
//  * BM_NominalDockingRun600s: one whole run (600 s, 6000 control steps at 10 Hz, RK4 and the
//    controller's prediction included); wheels unlimited and capture not ending the run, so
//    every run does exactly 6000 steps. Target: less than 1000 sb02md solves.
//  * BM_*NominalInstances: the CARE instances that run actually solves (A(x), the design B,
//    Q, R at every control step), by SolveCare cold, by SolveCare warm-started from the
//    previous step's P (what the controller does), and by sb02md.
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

/// Arg 1: the controller's warm start on (the default), 0: every solve cold.
void BM_NominalDockingRun600s(benchmark::State& state) {
  study::Study s = NominalStudy();
  s.simulation.control.sdre.warm_start = state.range(0) != 0;
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState initial = scenario::InitialPlantState(s.simulation, plant);
  for (auto _ : state) {
    // A law per run, as campaigns build one (the previous step's P lives in Simulate).
    const sim::ControlLaw law = scenario::MakeControlLaw(s.simulation, plant);
    const sim::RunMetrics m = sim::Simulate(plant, initial, law, s.simulation.settings);
    benchmark::DoNotOptimize(m.peak_wheel_momentum);
    state.counters["control_steps"] = m.control_steps;
  }
}
BENCHMARK(BM_NominalDockingRun600s)->Arg(1)->Arg(0)->ArgName("warm")->Unit(benchmark::kMillisecond);

struct SdreInstance {
  Eigen::Matrix<double, 12, 12> A;
  Eigen::Matrix<double, 12, 6> B;
  /// The controller's warm start: the previous step's solution extrapolated linearly,
  /// P_{k−1} + (P_{k−1} − P_{k−2}) (cold solves; just P_{k−1} at the second step).
  Eigen::Matrix<double, 12, 12> P_guess;
};

struct NominalSet {
  Eigen::Matrix<double, 12, 12> Q;
  Eigen::Matrix<double, 6, 6> R;
  riccati::CareOptions care;        ///< the controller's (closed loop by Lyapunov certificate)
  std::vector<SdreInstance> steps;  ///< every control step after the first
};

/// The SDRE problems of the nominal run at every control step, each with the guess the
/// controller's warm start receives.
const NominalSet& NominalInstances() {
  static const NominalSet set = [] {
    study::Study s = NominalStudy();
    s.simulation.settings.output_step = s.simulation.settings.control_period;
    const dynamics::Plant plant(s.simulation.plant);
    const control::SdreController controller(s.simulation.plant, s.simulation.control.sdre);
    NominalSet v;
    v.Q = controller.settings().Q;
    v.R = controller.settings().R;
    v.care = controller.settings().care;
    Eigen::Matrix<double, 12, 12> P_1;  // P_{k−1}
    Eigen::Matrix<double, 12, 12> P_2;  // P_{k−2}
    int solved = 0;
    const sim::TrajectoryObserver observer = [&](const sim::TrajectorySample& sample) {
      const control::SdcModel model = controller.Factorise(sample.t, sample.state);
      const Eigen::Matrix<double, 12, 6> B = controller.DesignInputMatrix(model);
      if (solved >= 1) {
        const Eigen::Matrix<double, 12, 12> guess =
            solved >= 2 ? Eigen::Matrix<double, 12, 12>(2.0 * P_1 - P_2) : P_1;
        v.steps.push_back({model.A, B, guess});
      }
      P_2 = P_1;
      P_1 = riccati::SolveCare<12, 6>(model.A, B, v.Q, v.R).P;
      ++solved;
    };
    sim::Simulate(plant, scenario::InitialPlantState(s.simulation, plant),
                  scenario::MakeControlLaw(s.simulation, plant), s.simulation.settings, observer);
    return v;
  }();
  return set;
}

/// SolveCare on every step of the nominal run, cold (`warm` false) or from the previous step's
/// P as the controller does; with the controller's options, or (`exact_abscissa`) with the
/// library defaults, which compute the exact closed-loop spectral abscissa instead of the
/// Lyapunov certificate (the solver as it was before issue 19's certificate).
void SolveNominalInstances(benchmark::State& state, bool warm, bool exact_abscissa = false) {
  const NominalSet& set = NominalInstances();
  const riccati::CareOptions options = exact_abscissa ? riccati::CareOptions{} : set.care;
  int certified = 0;
  std::size_t i = 0;
  int failures = 0;
  int split = 0;
  int rejected = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const SdreInstance& c = set.steps[i];
    const riccati::CareResult<12> r = riccati::SolveCare<12, 6>(
        c.A, c.B, set.Q, set.R, options, warm ? &c.P_guess : nullptr);
    certified += r.max_closed_loop_real_part_is_bound ? 1 : 0;
    benchmark::DoNotOptimize(r.P.data());
    failures += r.ok() ? 0 : 1;
    rejected += r.warm_start_rejected ? 1 : 0;
    split += r.method == riccati::CareMethod::kBlockSplit ? 1 : 0;
    iterations += r.iterations;
    i = (i + 1) % set.steps.size();
  }
  state.counters["failures"] = failures;
  state.counters["warm_start_rejected"] = rejected;
  state.counters["block_split_fraction"] =
      benchmark::Counter(split, benchmark::Counter::kAvgIterations);
  state.counters["instances"] = static_cast<double>(set.steps.size());
  state.counters["certified_fraction"] =
      benchmark::Counter(certified, benchmark::Counter::kAvgIterations);
  // Doubling iterations or warm-start steps per solve, both halves of the split together.
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

void BM_SolveCareNominalInstances(benchmark::State& state) { SolveNominalInstances(state, false); }
BENCHMARK(BM_SolveCareNominalInstances);

void BM_SolveCareWarmNominalInstances(benchmark::State& state) {
  SolveNominalInstances(state, true);
}
BENCHMARK(BM_SolveCareWarmNominalInstances);

void BM_SolveCareWarmNominalInstancesExactAbscissa(benchmark::State& state) {
  SolveNominalInstances(state, true, /*exact_abscissa=*/true);
}
BENCHMARK(BM_SolveCareWarmNominalInstancesExactAbscissa);

void BM_Sb02mdNominalInstances(benchmark::State& state) {
  const NominalSet& set = NominalInstances();
  std::vector<Eigen::MatrixXd> A, B;
  for (const SdreInstance& c : set.steps) {
    A.emplace_back(c.A);
    B.emplace_back(c.B);
  }
  const Eigen::MatrixXd Q = set.Q;
  const Eigen::MatrixXd R = set.R;
  riccati::testing::SlicotCare slicot(12, 6);
  std::size_t i = 0;
  int failures = 0;
  for (auto _ : state) {
    const riccati::testing::SlicotResult& r = slicot.SolveSb02md(A[i], B[i], Q, R);
    benchmark::DoNotOptimize(r.X.data());
    failures += r.ok() ? 0 : 1;
    i = (i + 1) % A.size();
  }
  state.counters["failures"] = failures;
}
BENCHMARK(BM_Sb02mdNominalInstances);

}  // namespace
