// Cost of width tuning against the LSPI run it serves (issue 6's "at most 20 LSPI runs"), in one
// process: the three-room maze, 20 walks x 300 (seed 2, trial 0), GGK with goals + uniform
// centers and the shift extension, p = 10, 20, 40.
//
//   cmake --preset release && cmake --build build -j2 --target width_tuner_benchmark
//   build/benchmarks/solvers/width_tuner_benchmark
//
// BM_Lspi: one LSPI run at sigma = 10 (the yardstick). BM_Evaluate: one objective evaluation with
// its gradient (merging the samples included). BM_Tune: one Tune call from the default screened
// starts for LSPI's policy at sigma = 10; the counter `evaluations` is per call.

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "ggk/bases/center_selection.h"
#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/kernel_distances.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_world.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/solvers/lspi.h"
#include "ggk/solvers/width_tuner.h"

#ifndef GGK_DATA_DIR
#define GGK_DATA_DIR "data"
#endif

namespace {

struct Setup {
  ggk::GridWorld maze = ggk::GridWorld::FromFile(GGK_DATA_DIR "/mazes/three_room.txt");
  ggk::SampleSet samples;
  std::unique_ptr<ggk::EstimatedModel> model;
  ggk::ExactSolution exact;
  std::vector<ggk::StateId> centers;
  Eigen::MatrixXd distances;
  std::vector<ggk::ActionId> policy;  // LSPI's at sigma = 10

  explicit Setup(int p) {
    ggk::Rng sampling = ggk::Rng::ForStream(2, 0, ggk::StreamPurpose::kSampling);
    ggk::RandomWalkSampler::Options protocol;
    protocol.num_walks = 20;
    protocol.walk_length = 300;
    samples = ggk::RandomWalkSampler(protocol).Sample(maze, sampling);
    model = std::make_unique<ggk::EstimatedModel>(samples, maze.num_states(), maze.num_actions());
    exact = ggk::SolveExactly(maze.TrueMdp(0.9), ggk::ExactSolverOptions());
    const ggk::Graph graph = ggk::BuildSampleGraph(samples, maze);
    ggk::Rng center_rng = ggk::Rng::ForStream(2, 0, ggk::StreamPurpose::kCenters);
    ggk::CenterOptions options;
    options.num_centers = p;
    centers = ggk::SelectCenters(options, maze, graph, center_rng);
    distances = ggk::GeodesicDistances(graph, centers, ggk::GeodesicDistanceOptions());
    policy = Lspi(10.0).policy;
  }

  ggk::Lspi::Result Lspi(double sigma) const {
    auto basis = std::make_shared<ggk::GaussianKernelBasis>(
        ggk::BasisType::kGeodesicGaussian, distances, std::vector<double>(centers.size(), sigma),
        centers);
    const ggk::StateActionBasis features(basis, maze.num_actions(), ggk::ActionExtension::kShift,
                                         model.get());
    return ggk::Lspi(ggk::Lspi::Options()).Run(features, samples, maze, 0.9);
  }

  ggk::WidthTuner::Problem Problem() const {
    ggk::WidthTuner::Problem problem;
    problem.distances = &distances;
    problem.extension = ggk::ActionExtension::kShift;
    problem.model = model.get();
    problem.samples = &samples;
    problem.domain = &maze;
    problem.exact = &exact;
    return problem;
  }
};

const Setup& SetupOf(int p) {
  static std::map<int, std::unique_ptr<Setup>> cache;
  auto& slot = cache[p];
  if (!slot) slot = std::make_unique<Setup>(p);
  return *slot;
}

ggk::WidthTuner::Options OptionsOf(int objective) {
  ggk::WidthTuner::Options options;
  options.objective = static_cast<ggk::WidthObjective>(objective);
  return options;
}

void BM_Lspi(benchmark::State& state) {
  const Setup& setup = SetupOf(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(setup.Lspi(10.0));
}

// range(1): 0 cv-td, 1 mspbe, 2 oracle-mse (WidthObjective's order).
void BM_Evaluate(benchmark::State& state) {
  const Setup& setup = SetupOf(static_cast<int>(state.range(0)));
  const ggk::WidthTuner tuner(OptionsOf(static_cast<int>(state.range(1))));
  const auto problem = setup.Problem();
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tuner.Evaluate(
        problem, setup.policy, Eigen::VectorXd::Constant(1, std::log(10.0)), &gradient));
  }
  state.SetLabel(ggk::ToString(static_cast<ggk::WidthObjective>(state.range(1))));
}

void BM_Tune(benchmark::State& state) {
  const Setup& setup = SetupOf(static_cast<int>(state.range(0)));
  const ggk::WidthTuner tuner(OptionsOf(static_cast<int>(state.range(1))));
  const auto problem = setup.Problem();
  ggk::WidthTuner::Summary summary;
  for (auto _ : state) benchmark::DoNotOptimize(tuner.Tune(problem, setup.policy, &summary));
  state.counters["evaluations"] = summary.evaluations;
  state.counters["sigma"] = summary.sigmas[0];
  state.SetLabel(ggk::ToString(static_cast<ggk::WidthObjective>(state.range(1))));
}

BENCHMARK(BM_Lspi)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Evaluate)->ArgsProduct({{10, 20, 40}, {0, 1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Tune)->ArgsProduct({{10, 20, 40}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
