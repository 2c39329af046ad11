// Construction time of each basis family against the number of states n and functions p.
//
//   cmake --preset release && cmake --build build -j2 --target basis_benchmark
//   build/benchmarks/bases/basis_benchmark
//
// Graphs: the full 4-neighbour graph of random mazes (25% walls, largest component) with about
// n states. GGK and OGK use goals + uniform centers; GGK runs its p BFS queries on one thread.

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "ggk/bases/diffusion_wavelet_basis.h"
#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/laplacian_eigen_basis.h"
#include "ggk/bases/ordinary_gaussian_basis.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/domains/random_maze.h"

namespace {

struct Maze {
  std::unique_ptr<ggk::GridWorld> world;
  ggk::Graph graph;
};

const Maze& MazeOf(int states) {
  static std::map<int, Maze> cache;
  auto it = cache.find(states);
  if (it == cache.end()) {
    ggk::RandomMazeOptions options;
    options.wall_probability = 0.25;
    options.width = options.height = static_cast<int>(std::ceil(std::sqrt(states / 0.72)));
    auto world = std::make_unique<ggk::GridWorld>(
        ggk::GridWorld::FromString(ggk::GenerateRandomMaze(options), "random"));
    ggk::Graph graph = ggk::BuildGridGraph(*world);
    it = cache.emplace(states, Maze{std::move(world), std::move(graph)}).first;
  }
  return it->second;
}

std::vector<ggk::StateId> Centers(const Maze& maze, int p) {
  std::vector<ggk::StateId> centers;
  const int n = maze.world->num_states();
  for (int j = 0; j < p; ++j)
    centers.push_back(static_cast<ggk::StateId>(static_cast<long long>(j) * n / p));
  return centers;
}

void Label(benchmark::State& state, const Maze& maze) {
  state.counters["states"] = maze.world->num_states();
}

void BM_Basis_GGK(benchmark::State& state) {
  const Maze& maze = MazeOf(static_cast<int>(state.range(0)));
  ggk::GeodesicGaussianBasis::Options options;
  options.sigma = 5.0;
  options.num_threads = 1;
  const auto centers = Centers(maze, static_cast<int>(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ggk::GeodesicGaussianBasis(maze.graph, centers, options).values().data());
  Label(state, maze);
}

void BM_Basis_OGK(benchmark::State& state) {
  const Maze& maze = MazeOf(static_cast<int>(state.range(0)));
  const auto centers = Centers(maze, static_cast<int>(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(ggk::OrdinaryGaussianBasis(*maze.world, centers, 5.0).values().data());
  Label(state, maze);
}

void RunGle(benchmark::State& state, bool dense, bool spectra = false) {
  const Maze& maze = MazeOf(static_cast<int>(state.range(0)));
  ggk::LaplacianEigenBasis::Options options;
  options.num_features = static_cast<int>(state.range(1));
  options.dense_threshold = dense ? 1 << 30 : 0;
  options.spectra_first_pass = spectra;
  if (state.range(2) > 0) options.num_threads = static_cast<int>(state.range(2));
  for (auto _ : state)
    benchmark::DoNotOptimize(ggk::LaplacianEigenBasis(maze.graph, options).values().data());
  Label(state, maze);
}
// Third argument: threads (0: all). Lanczos is ggk's thick-restart first pass, Spectra its
// SymEigsShiftSolver on the same factorisation, for the same-process ratio.
void BM_Basis_GLE_Lanczos(benchmark::State& state) { RunGle(state, false); }
void BM_Basis_GLE_Spectra(benchmark::State& state) { RunGle(state, false, true); }
void BM_Basis_GLE_Dense(benchmark::State& state) { RunGle(state, true); }

void BM_Basis_DW(benchmark::State& state) {
  const Maze& maze = MazeOf(static_cast<int>(state.range(0)));
  ggk::DiffusionWaveletBasis::Options options;
  options.num_features = 40;
  for (auto _ : state)
    benchmark::DoNotOptimize(ggk::DiffusionWaveletBasis(maze.graph, options).values().data());
  Label(state, maze);
  // Why a sparse tree does not pay at precision 1e-10: the share of entries above the precision
  // in the first level's Q and in the second level's operator (docs/performance.md).
  options.keep_levels = true;
  const ggk::DiffusionWaveletBasis kept(maze.graph, options);
  const auto density = [&](const Eigen::MatrixXd& m) {
    return m.size() == 0 ? 0.0
                         : static_cast<double>((m.array().abs() > options.precision).count()) /
                               static_cast<double>(m.size());
  };
  state.counters["q1_density"] = density(kept.levels().front().q);
  if (kept.levels().size() > 1)
    state.counters["m2_density"] = density(kept.levels()[1].operator_matrix);
}

// The spectral construction (sparse inertia counts and shift-invert Lanczos on I - T^2 above
// 1,000 states), same p and precision; counters: the finest level built and the size of the
// built levels' dictionary.
void BM_Basis_DW_Spectral(benchmark::State& state) {
  const Maze& maze = MazeOf(static_cast<int>(state.range(0)));
  ggk::DiffusionWaveletBasis::Options options;
  options.num_features = 40;
  options.construction = ggk::DiffusionWaveletConstruction::kSpectral;
  int first_level = 0;
  int dictionary = 0;
  for (auto _ : state) {
    const ggk::DiffusionWaveletBasis basis(maze.graph, options);
    benchmark::DoNotOptimize(basis.values().data());
    first_level = basis.first_level();
    dictionary = basis.dictionary_size();
  }
  Label(state, maze);
  state.counters["first_level"] = first_level;
  state.counters["dictionary"] = dictionary;
}

}  // namespace

BENCHMARK(BM_Basis_GGK)
    ->ArgsProduct({{1000, 10000, 100000}, {10, 40, 100}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Basis_OGK)
    ->ArgsProduct({{1000, 10000, 100000}, {10, 40, 100}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Basis_GLE_Lanczos)
    ->ArgsProduct({{300, 1000, 3000, 10000, 100000}, {40}, {0}})
    ->Args({100000, 40, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Basis_GLE_Spectra)
    ->ArgsProduct({{300, 1000, 3000, 10000, 100000}, {40}, {0}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Basis_GLE_Dense)
    ->ArgsProduct({{300, 1000, 3000}, {40}, {0}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Basis_DW)->Args({300})->Args({1000})->Args({2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Basis_DW_Spectral)
    ->Args({300})
    ->Args({1000})
    ->Args({2000})
    ->Args({10000})
    ->Args({100000})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
