// LSPI on sparse against dense features (issue 17): the same samples, centers and kernel values,
// once in a sparse basis (tabular; GGK with a compact support C = 3) and once in a dense copy of
// it, so that each pair of rows is a ratio between two layouts of one problem. Generated grid
// mazes (random walls, largest component, one goal, gamma 0.9), 10 n samples (random walks of
// 100 steps), at most 20 LSPI iterations. Run:
//   cmake --build build -j2 --target lspi_benchmark && build/benchmarks/solvers/lspi_benchmark

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/tabular_basis.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_world.h"
#include "ggk/domains/random_maze.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/solvers/lspi.h"
#include "testing/dense_copy_basis.h"

namespace {

struct Problem {
  std::unique_ptr<ggk::GridWorld> maze;
  ggk::SampleSet samples;
  ggk::Graph graph;
  std::unique_ptr<ggk::EstimatedModel> model;
};

const Problem& ProblemOf(int states) {
  static std::map<int, Problem> cache;
  auto it = cache.find(states);
  if (it == cache.end()) {
    ggk::RandomMazeOptions options;
    options.wall_probability = 0.25;
    options.width = options.height = static_cast<int>(std::ceil(std::sqrt(states / 0.72)));
    options.seed = 3;
    Problem problem;
    problem.maze = std::make_unique<ggk::GridWorld>(
        ggk::GridWorld::FromString(ggk::GenerateRandomMaze(options), "random"));
    ggk::RandomWalkSampler::Options protocol;
    protocol.num_walks = problem.maze->num_states() / 10;
    protocol.walk_length = 100;
    ggk::Rng rng(5);
    problem.samples = ggk::RandomWalkSampler(protocol).Sample(*problem.maze, rng);
    problem.graph = ggk::BuildSampleGraph(problem.samples, *problem.maze);
    problem.model = std::make_unique<ggk::EstimatedModel>(
        problem.samples, problem.maze->num_states(), problem.maze->num_actions());
    it = cache.emplace(states, std::move(problem)).first;
  }
  return it->second;
}

std::shared_ptr<const ggk::StateBasis> Basis(const Problem& problem, bool tabular, int kernels) {
  if (tabular) return std::make_shared<ggk::TabularBasis>(problem.maze->num_states());
  std::vector<ggk::StateId> centers;
  const int n = problem.maze->num_states();
  for (int j = 0; j < kernels; ++j)
    centers.push_back(static_cast<ggk::StateId>(static_cast<long long>(j) * n / kernels));
  ggk::GeodesicGaussianBasis::Options options;
  options.sigma = 5.0;
  options.support = 3.0;
  return std::make_shared<ggk::GeodesicGaussianBasis>(problem.graph, centers, options);
}

void Run(benchmark::State& state, bool tabular, bool dense) {
  const Problem& problem = ProblemOf(static_cast<int>(state.range(0)));
  const int kernels = tabular ? 0 : static_cast<int>(state.range(1));
  std::shared_ptr<const ggk::StateBasis> basis = Basis(problem, tabular, kernels);
  if (dense) basis = std::make_shared<ggk::testing::DenseCopyBasis>(*basis);
  const ggk::StateActionBasis features(
      basis, 4, tabular ? ggk::ActionExtension::kCopy : ggk::ActionExtension::kShift,
      problem.model.get());
  ggk::Lspi::Options options;
  options.lstd.solver = dense ? ggk::LinearSolverType::kDenseQr : ggk::LinearSolverType::kAuto;
  ggk::Lspi::Summary summary;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        ggk::Lspi(options).Run(features, problem.samples, *problem.maze, 0.9, &summary).weights);
  }
  state.counters["states"] = problem.maze->num_states();
  state.counters["features"] = features.num_features();
  state.counters["iterations"] = summary.iterations;
  state.counters["nnz"] = static_cast<double>(summary.history.back().lstd.nnz);
  state.SetLabel(ggk::ToString(summary.history.back().lstd.solver));
}

void BM_Lspi_Tabular_Sparse(benchmark::State& state) { Run(state, true, false); }
void BM_Lspi_Tabular_Dense(benchmark::State& state) { Run(state, true, true); }
void BM_Lspi_GgkSupport3_Sparse(benchmark::State& state) { Run(state, false, false); }
void BM_Lspi_GgkSupport3_Dense(benchmark::State& state) { Run(state, false, true); }

}  // namespace

BENCHMARK(BM_Lspi_Tabular_Sparse)->Arg(300)->Arg(800)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lspi_Tabular_Dense)->Arg(300)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lspi_GgkSupport3_Sparse)
    ->ArgsProduct({{3000, 10000}, {100, 300}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lspi_GgkSupport3_Dense)
    ->ArgsProduct({{3000, 10000}, {100, 300}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
