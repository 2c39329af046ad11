// Exact solvers on generated grid mazes (random walls, largest component, goal reward +1,
// absorbing goal, gamma 0.9, tolerance 1e-10). Run:
// build-bench/benchmarks/solvers/exact_solver_benchmark

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "ggk/domains/grid_world.h"
#include "ggk/domains/random_maze.h"
#include "ggk/solvers/policy_iteration.h"
#include "ggk/solvers/value_iteration.h"

namespace {

// A maze with about `states` free cells: 25% walls on a square grid, largest component kept.
const ggk::Mdp& MazeMdp(int states) {
  static std::map<int, std::unique_ptr<ggk::Mdp>> cache;
  auto& slot = cache[states];
  if (!slot) {
    ggk::RandomMazeOptions options;
    options.wall_probability = 0.25;
    options.width = options.height = static_cast<int>(std::ceil(std::sqrt(states / 0.72)));
    options.seed = 1;
    const ggk::GridWorld maze =
        ggk::GridWorld::FromString(ggk::GenerateRandomMaze(options), "random");
    slot = std::make_unique<ggk::Mdp>(maze.TrueMdp(0.9));
  }
  return *slot;
}

void Report(benchmark::State& state, const ggk::Mdp& mdp, const ggk::ExactSolverSummary& summary) {
  state.counters["states"] = mdp.num_states();
  state.counters["iterations"] = summary.iterations;
  state.counters["bytes_per_pair"] = static_cast<double>(mdp.transition_memory_bytes()) /
                                     (static_cast<double>(mdp.num_states()) * mdp.num_actions());
  state.SetItemsProcessed(state.iterations() * mdp.num_states());
}

void RunValueIteration(benchmark::State& state, ggk::ValueIterationSweep sweep) {
  const ggk::Mdp& mdp = MazeMdp(static_cast<int>(state.range(0)));
  ggk::ValueIteration::Options options;
  options.tolerance = 1e-10;
  options.sweep = sweep;
  const ggk::ValueIteration solver(options);
  ggk::ExactSolverSummary summary;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Solve(mdp, &summary));
  Report(state, mdp, summary);
}

void BM_ValueIteration(benchmark::State& state) {
  RunValueIteration(state, ggk::ValueIterationSweep::kGaussSeidelRewardOrder);
}
void BM_ValueIteration_Jacobi(benchmark::State& state) {
  RunValueIteration(state, ggk::ValueIterationSweep::kJacobi);
}
void BM_ValueIteration_GaussSeidel(benchmark::State& state) {
  RunValueIteration(state, ggk::ValueIterationSweep::kGaussSeidel);
}

void BM_PolicyIteration(benchmark::State& state) {
  const ggk::Mdp& mdp = MazeMdp(static_cast<int>(state.range(0)));
  const ggk::PolicyIteration solver{ggk::PolicyIteration::Options()};
  ggk::ExactSolverSummary summary;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Solve(mdp, &summary));
  Report(state, mdp, summary);
}

}  // namespace

BENCHMARK(BM_ValueIteration)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValueIteration_GaussSeidel)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValueIteration_Jacobi)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolicyIteration)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
