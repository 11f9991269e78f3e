/// CARE solvers per solve on SDRE-shaped 12×6 instances (tests/riccati/sdre_instances.h):
/// SolveCareSchur, SolveCareDoubling, SolveCare and SLICOT SB02MD / SB02OD on the same set.
/// Each benchmark iteration solves the next instance of a fixed set of kInstances.
/// Run: riccati_bench --benchmark_repetitions=15 --benchmark_report_aggregates_only=true
/// (single thread; compare the medians).
#include <vector>

#include <benchmark/benchmark.h>

#include "riccati/care.h"
#include "riccati/care_internal.h"
#include "sdre_instances.h"
#include "slicot_oracle.h"

namespace {

using tumbledock::riccati::CareResult;
using tumbledock::riccati::testing::CareInstance;

constexpr int kInstances = 64;
constexpr std::uint64_t kSeed = 20240611;

const std::vector<CareInstance>& RandomInstances() {
  static const std::vector<CareInstance> instances = [] {
    std::vector<CareInstance> v;
    for (int i = 0; i < kInstances; ++i) {
      v.push_back(tumbledock::riccati::testing::MakeSdreInstance(kSeed, i));
    }
    return v;
  }();
  return instances;
}

/// Exactly block-diagonal (attitude | translation) near-equilibrium instances.
const std::vector<CareInstance>& BlockDiagonalInstances() {
  static const std::vector<CareInstance> instances = [] {
    std::vector<CareInstance> v;
    for (int i = 0; i < kInstances; ++i) {
      v.push_back(tumbledock::riccati::testing::MakeNearEquilibriumInstance(
          kSeed, i, /*perturbation=*/1e-3, /*coupled=*/false, /*orbital_terms=*/true));
    }
    return v;
  }();
  return instances;
}

struct DynamicInstance {
  Eigen::MatrixXd A, B, Q, R;
};

const std::vector<DynamicInstance>& DynamicRandomInstances() {
  static const std::vector<DynamicInstance> instances = [] {
    std::vector<DynamicInstance> v;
    for (const CareInstance& c : RandomInstances()) v.push_back({c.A, c.B, c.Q, c.R});
    return v;
  }();
  return instances;
}

template <CareResult<12> (*Solver)(const Eigen::Matrix<double, 12, 12>&,
                                   const Eigen::Matrix<double, 12, 6>&,
                                   const Eigen::Matrix<double, 12, 12>&,
                                   const Eigen::Matrix<double, 6, 6>&,
                                   const tumbledock::riccati::CareOptions&)>
void RunSolver(benchmark::State& state, const std::vector<CareInstance>& instances) {
  const tumbledock::riccati::CareOptions options;
  std::size_t i = 0;
  int failures = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const CareInstance& c = instances[i];
    const CareResult<12> result = Solver(c.A, c.B, c.Q, c.R, options);
    benchmark::DoNotOptimize(result.P.data());
    failures += result.ok() ? 0 : 1;
    iterations += result.iterations;
    i = (i + 1) % instances.size();
  }
  state.counters["failures"] = failures;
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

void BM_SolveCareSchur(benchmark::State& state) {
  RunSolver<tumbledock::riccati::SolveCareSchur<12, 6>>(state, RandomInstances());
}
void BM_SolveCareDoubling(benchmark::State& state) {
  RunSolver<tumbledock::riccati::SolveCareDoubling<12, 6>>(state, RandomInstances());
}
/// SolveCare without a guess, as a plain function pointer (its guess parameter defaults).
CareResult<12> SolveCareCold(const Eigen::Matrix<double, 12, 12>& A,
                             const Eigen::Matrix<double, 12, 6>& B,
                             const Eigen::Matrix<double, 12, 12>& Q,
                             const Eigen::Matrix<double, 6, 6>& R,
                             const tumbledock::riccati::CareOptions& options) {
  return tumbledock::riccati::SolveCare<12, 6>(A, B, Q, R, options);
}
void BM_SolveCare(benchmark::State& state) {
  RunSolver<SolveCareCold>(state, RandomInstances());
}
void BM_SolveCareBlockDiagonal(benchmark::State& state) {
  RunSolver<SolveCareCold>(state, BlockDiagonalInstances());
}

void BM_Sb02md(benchmark::State& state) {
  const bool scale = state.range(0) != 0;
  tumbledock::riccati::testing::SlicotCare slicot(12, 6);
  const std::vector<DynamicInstance>& instances = DynamicRandomInstances();
  std::size_t i = 0;
  int failures = 0;
  for (auto _ : state) {
    const DynamicInstance& c = instances[i];
    const tumbledock::riccati::testing::SlicotResult& result =
        slicot.SolveSb02md(c.A, c.B, c.Q, c.R, scale);
    benchmark::DoNotOptimize(result.X.data());
    failures += result.ok() ? 0 : 1;
    i = (i + 1) % instances.size();
  }
  state.counters["failures"] = failures;
}

void BM_Sb02od(benchmark::State& state) {
  tumbledock::riccati::testing::SlicotCare slicot(12, 6);
  const std::vector<DynamicInstance>& instances = DynamicRandomInstances();
  std::size_t i = 0;
  int failures = 0;
  for (auto _ : state) {
    const DynamicInstance& c = instances[i];
    const tumbledock::riccati::testing::SlicotResult& result =
        slicot.SolveSb02od(c.A, c.B, c.Q, c.R);
    benchmark::DoNotOptimize(result.X.data());
    failures += result.ok() ? 0 : 1;
    i = (i + 1) % instances.size();
  }
  state.counters["failures"] = failures;
}

/// Cost breakdown of the diagnostics every solve computes.
void BM_ClosedLoopMaxRealPart(benchmark::State& state) {
  const std::vector<CareInstance>& instances = RandomInstances();
  std::vector<Eigen::Matrix<double, 12, 12>> closed;
  for (const CareInstance& c : instances) {
    const CareResult<12> r = tumbledock::riccati::SolveCareSchur<12, 6>(c.A, c.B, c.Q, c.R);
    const Eigen::Matrix<double, 12, 12> G = c.B * c.R.inverse() * c.B.transpose();
    closed.push_back(c.A - G * r.P);
  }
  std::size_t i = 0;
  const long method = state.range(0);
  for (auto _ : state) {
    const Eigen::Matrix<double, 12, 12>& X = closed[i];
    benchmark::DoNotOptimize(
        method == 0   ? tumbledock::riccati::internal::MaxRealEigenvalue<12>(X)
        : method == 1 ? tumbledock::riccati::internal::MaxRealEigenvalueEigen<12>(X)
                      : tumbledock::riccati::internal::MaxRealEigenvalueLapack<12>(X));
    i = (i + 1) % closed.size();
  }
}

void BM_RelativeResidual(benchmark::State& state) {
  const std::vector<CareInstance>& instances = RandomInstances();
  std::vector<Eigen::Matrix<double, 12, 12>> P;
  std::vector<Eigen::Matrix<double, 12, 12>> G;
  for (const CareInstance& c : instances) {
    P.push_back(tumbledock::riccati::SolveCareSchur<12, 6>(c.A, c.B, c.Q, c.R).P);
    G.push_back(c.B * c.R.inverse() * c.B.transpose());
  }
  std::size_t i = 0;
  Eigen::Matrix<double, 12, 12> A_closed;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tumbledock::riccati::internal::RelativeResidual<12>(
        instances[i].A, G[i], instances[i].Q, P[i], A_closed));
    i = (i + 1) % P.size();
  }
}

BENCHMARK(BM_SolveCareSchur);
BENCHMARK(BM_SolveCareDoubling);
BENCHMARK(BM_SolveCare);
BENCHMARK(BM_SolveCareBlockDiagonal);
BENCHMARK(BM_Sb02md)->Arg(1)->ArgName("scaled");
BENCHMARK(BM_Sb02md)->Arg(0)->ArgName("scaled");
BENCHMARK(BM_Sb02od);
// 0: ours (spectral_abscissa.h), 1: Eigen RealSchur, 2: LAPACK dgehrd + dhseqr.
BENCHMARK(BM_ClosedLoopMaxRealPart)->Arg(0)->ArgName("method");
BENCHMARK(BM_ClosedLoopMaxRealPart)->Arg(1)->ArgName("method");
BENCHMARK(BM_ClosedLoopMaxRealPart)->Arg(2)->ArgName("method");
BENCHMARK(BM_RelativeResidual);

}  // namespace

BENCHMARK_MAIN();
