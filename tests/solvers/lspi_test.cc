#include "ggk/solvers/lspi.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/bases/tabular_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/policy_metrics.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// With tabular features and all pairs sampled on a deterministic maze, LSPI is policy iteration
// on the true model: it must end at an optimal policy, which the exact solver confirms.
TEST(Lspi, TabularFeaturesReachAnOptimalPolicy) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  Rng rng(21);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 40;
  protocol.walk_length = 300;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const StateActionBasis features(std::make_shared<TabularBasis>(maze.num_states()), 4,
                                  ActionExtension::kCopy);
  Lspi::Options options;
  options.max_iterations = 60;  // policy iteration needs about the maze diameter (15) steps here
  Lspi::Summary summary;
  const Lspi::Result result = Lspi(options).Run(features, samples, maze, 0.9, &summary);
  EXPECT_EQ(summary.termination, Lspi::Termination::kConverged) << summary.message;
  const ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
  const PolicyMetrics metrics = EvaluatePolicy(maze, exact, result.q, result.policy);
  EXPECT_EQ(metrics.fraction_optimal, 1.0);
  EXPECT_EQ(metrics.fraction_locally_optimal, 1.0);
  EXPECT_LT(metrics.mse, 1e-18);
  // History: one record per iteration, the last below the tolerance.
  ASSERT_EQ(static_cast<int>(summary.history.size()), summary.iterations);
  EXPECT_LT(summary.history.back().weight_change, options.weight_tolerance);
}

TEST(Lspi, StopsAtTheIterationCapAndSaysSo) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  Rng rng(2);
  RandomWalkSampler::Options protocol;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const StateActionBasis features(std::make_shared<TabularBasis>(maze.num_states()), 4,
                                  ActionExtension::kCopy);
  Lspi::Options options;
  options.max_iterations = 2;
  Lspi::Summary summary;
  Lspi(options).Run(features, samples, maze, 0.9, &summary);
  EXPECT_EQ(summary.termination, Lspi::Termination::kMaxIterations);
  EXPECT_EQ(summary.iterations, 2);
  EXPECT_THAT(summary.message, ::testing::HasSubstr("max-iterations"));
}

TEST(Lspi, FirstPolicyTakesTheLowestAllowedAction) {
  // One iteration from w = 0: the evaluated policy pi_0 is the lowest allowed action, so with
  // tabular features Q-hat(s, a) after it is the exact Q of pi_0.
  const GridWorld maze = GridWorld::FromString("...\n..G\n", "small");
  Rng rng(4);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 50;
  protocol.walk_length = 50;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const StateActionBasis features(std::make_shared<TabularBasis>(maze.num_states()), 4,
                                  ActionExtension::kCopy);
  Lspi::Options options;
  options.max_iterations = 1;
  const Lspi::Result result = Lspi(options).Run(features, samples, maze, 0.9);
  // The top-left cell's lowest allowed action is down (1); the cell below it moves right twice to
  // G.
  const StateId top_left = maze.StateAt(1, 2);
  EXPECT_NEAR(result.q(top_left, GridWorld::kDown), 0.0, 1e-12);  // pi_0 from (1,1) is up: a loop
  EXPECT_NEAR(result.q(maze.StateAt(2, 1), GridWorld::kRight), 1.0, 1e-12);
}

TEST(Lspi, RejectsBadInput) {
  Lspi::Options options;
  options.max_iterations = 0;
  EXPECT_THROW(Lspi{options}, InvalidArgument);
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const StateActionBasis features(std::make_shared<TabularBasis>(maze.num_states()), 4,
                                  ActionExtension::kCopy);
  EXPECT_THROW(Lspi(Lspi::Options()).Run(features, SampleSet(), maze, 0.9), InvalidArgument);
  const StateActionBasis wrong(std::make_shared<TabularBasis>(5), 4, ActionExtension::kCopy);
  SampleSet one;
  one.push_back({0, 1, 0.0, 1, false});
  EXPECT_THROW(Lspi(Lspi::Options()).Run(wrong, one, maze, 0.9), InvalidArgument);
}

}  // namespace
}  // namespace ggk
