#include "ggk/solvers/width_tuner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/graph/shortest_path_engine.h"
#include "ggk/solvers/exact_solver.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// A GGK problem on the Sutton maze: shortest-path distances from 6 centers on the sample graph.
struct MazeProblem {
  GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  SampleSet samples;
  Eigen::MatrixXd distances;
  ExactSolution exact;
  std::vector<ActionId> policy;
  std::unique_ptr<EstimatedModel> model;

  MazeProblem() {
    Rng rng(8);
    RandomWalkSampler::Options protocol;
    protocol.num_walks = 10;
    protocol.walk_length = 200;
    samples = RandomWalkSampler(protocol).Sample(maze, rng);
    const Graph graph = BuildSampleGraph(samples, maze);
    auto engine = ShortestPathEngine::Create(ShortestPathEngine::Options());
    engine->Preprocess(graph);
    const std::vector<NodeId> centers = {static_cast<NodeId>(maze.goals()[0]), 3, 12, 20, 33, 44};
    const DistanceTable table = engine->ManyToAll(centers);
    distances.resize(maze.num_states(), 6);
    for (int j = 0; j < 6; ++j) {
      for (StateId s = 0; s < maze.num_states(); ++s) distances(s, j) = table.at(j, s);
    }
    exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
    policy = exact.policy;
    model = std::make_unique<EstimatedModel>(samples, maze.num_states(), 4);
  }
  WidthTuner::Problem Problem(ActionExtension extension) const {
    WidthTuner::Problem p;
    p.distances = &distances;
    p.extension = extension;
    p.model = model.get();
    p.samples = &samples;
    p.domain = &maze;
    p.exact = &exact;
    return p;
  }
};

struct GradientCase {
  WidthObjective objective;
  bool per_kernel;
  ActionExtension extension;
};

class WidthTunerGradient : public ::testing::TestWithParam<GradientCase> {};

TEST_P(WidthTunerGradient, EqualsCentralFiniteDifferences) {
  const GradientCase c = GetParam();
  const MazeProblem maze;
  WidthTuner::Options options;
  options.objective = c.objective;
  options.per_kernel = c.per_kernel;
  const WidthTuner tuner(options);
  const WidthTuner::Problem problem = maze.Problem(c.extension);
  Eigen::VectorXd theta(c.per_kernel ? 6 : 1);
  for (Eigen::Index q = 0; q < theta.size(); ++q)
    theta[q] = std::log(1.5 + 0.7 * static_cast<double>(q));
  Eigen::VectorXd gradient;
  const double value = tuner.Evaluate(problem, maze.policy, theta, &gradient);
  ASSERT_TRUE(std::isfinite(value));
  ASSERT_GT(value, 0.0);
  ASSERT_GT(gradient.cwiseAbs().maxCoeff(), 1e-6);  // a real slope, not a flat spot
  for (Eigen::Index q = 0; q < theta.size(); ++q) {
    const double h = 1e-5;
    Eigen::VectorXd up = theta, down = theta;
    up[q] += h;
    down[q] -= h;
    const double numeric =
        (tuner.Evaluate(problem, maze.policy, up) - tuner.Evaluate(problem, maze.policy, down)) /
        (2 * h);
    EXPECT_NEAR(gradient[q], numeric, 1e-5 * std::max(1.0, std::abs(numeric)) + 1e-9)
        << "parameter " << q;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Objectives, WidthTunerGradient,
    ::testing::Values(GradientCase{WidthObjective::kCvTd, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kCvTd, true, ActionExtension::kShift},
                      GradientCase{WidthObjective::kCvTd, true, ActionExtension::kCopy},
                      GradientCase{WidthObjective::kOracleMse, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kOracleMse, true, ActionExtension::kCopy}),
    [](const auto& param_info) {
      return ToString(param_info.param.objective).substr(0, 2) +
             (param_info.param.per_kernel ? "_per_kernel_" : "_global_") +
             ToString(param_info.param.extension);
    });

// A corridor whose Q of the "right" policy is exactly w* K(s; sigma* = 3): the rewards are built
// so that the TD errors vanish at sigma* and nowhere else, so the CV-TD minimum is sigma*.
TEST(WidthTuner, FindsTheWidthOfAnExactlyRepresentableValueFunction) {
  const GridWorld corridor = GridWorld::FromString("...............G\n", "corridor");
  const int n = corridor.num_states();
  Eigen::MatrixXd distances(n, 1);
  for (StateId s = 0; s < n; ++s) distances(s, 0) = std::abs(s - 4);
  const double sigma_star = 3.0;
  const auto q = [&](StateId s) {
    return 2.0 * std::exp(-distances(s, 0) * distances(s, 0) / (2 * sigma_star * sigma_star));
  };
  SampleSet samples;
  for (int repeat = 0; repeat < 5; ++repeat) {
    for (StateId s = 0; s + 1 < n; ++s) {
      const bool absorbing = s + 1 == n - 1;
      samples.push_back(
          {s, GridWorld::kRight, q(s) - (absorbing ? 0.0 : 0.9 * q(s + 1)), s + 1, absorbing});
    }
  }
  std::vector<ActionId> policy(n, GridWorld::kRight);
  policy[n - 1] = kNoAction;
  WidthTuner::Problem problem;
  problem.distances = &distances;
  problem.extension = ActionExtension::kCopy;
  problem.samples = &samples;
  problem.domain = &corridor;
  WidthTuner::Options options;
  options.ridge = 0.0;
  WidthTuner::Summary summary;
  const std::vector<double> sigmas = WidthTuner(options).Tune(problem, policy, &summary);
  ASSERT_EQ(sigmas.size(), 1u);
  EXPECT_NEAR(sigmas[0], sigma_star, 1e-4);
  EXPECT_LT(summary.objective_after, 1e-16);
  EXPECT_GT(summary.objective_before, summary.objective_after);
  EXPECT_FALSE(summary.ceres_report.empty());
}

TEST(WidthTuner, IsDeterministicAndRejectsBadOptions) {
  const MazeProblem maze;
  WidthTuner::Options options;
  options.starts = {2.0};
  options.max_iterations = 5;
  const WidthTuner tuner(options);
  const auto problem = maze.Problem(ActionExtension::kShift);
  EXPECT_EQ(tuner.Tune(problem, maze.policy), tuner.Tune(problem, maze.policy));
  WidthTuner::Options bad;
  bad.min_sigma = 0.0;
  EXPECT_THROW(WidthTuner{bad}, InvalidArgument);
  bad = WidthTuner::Options();
  bad.starts = {100.0};
  EXPECT_THAT([&] { WidthTuner{bad}; }, ::testing::ThrowsMessage<InvalidArgument>(
                                            ::testing::HasSubstr("start 100 is outside")));
  bad = WidthTuner::Options();
  bad.folds = 1;
  EXPECT_THROW(WidthTuner{bad}, InvalidArgument);
  EXPECT_THROW(tuner.Evaluate(problem, maze.policy, Eigen::VectorXd::Zero(3)), InvalidArgument);
  EXPECT_THROW(WidthObjectiveFromString("mspbe"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
