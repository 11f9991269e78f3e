// A reduced spherical Monte Carlo (64 cases, 300 s each, H_max = 1 N·m·s) on 1 and on 2 threads in
// the same run: the 2-thread speed-up of the campaign engine. The engine keeps no record after its
// journal line is written, so memory is flat in N. Outputs go to a temporary folder.
// 64 cases, not fewer: with 16 the last long case leaves one thread idle and hides the speed-up.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/campaign.h"
#include "study/study.h"

namespace {

using namespace tumbledock;

void BM_SphericalMonteCarlo(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const nlohmann::json document = nlohmann::json::parse(R"({
    "schema_version": 1, "kind": "montecarlo", "name": "bench-mc", "seed": 5,
    "actuators": {"wheel_momentum_max_Nms": 1.0},
    "simulation": {"duration_s": 300},
    "campaign": {"cases": 64, "sampling": "lhs", "parameters": {
      "debris_spin_deg_s": {"distribution": "uniform", "min": 0, "max": 23.9},
      "debris_spin_direction": {"distribution": "sphere"},
      "misalignment_mm": {"distribution": "uniform", "min": 0, "max": 15},
      "R_wheel": {"distribution": "uniform", "min": 120, "max": 200}}}})");
  const study::Study s = study::LoadStudyFromJson(document, "bench");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tumbledock-campaign-bench-" + std::to_string(threads));
  std::filesystem::create_directories(dir);
  const analysis::CaseSampler sampler(s.campaign);
  const analysis::CaseFunction run_case = [&s](const scenario::CaseParameters& parameters) {
    return scenario::RunCaseAt(s.simulation, parameters, s.assumed_misalignment_follows_true);
  };
  analysis::CampaignOptions options;
  options.directory = dir.string();
  options.threads = threads;
  options.study_text = s.resolved.dump();
  for (auto _ : state) {
    const analysis::CampaignRun run = analysis::RunCampaign(sampler, run_case, options);
    benchmark::DoNotOptimize(run.finished);
  }
  state.counters["cases_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * s.campaign.cases), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SphericalMonteCarlo)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
