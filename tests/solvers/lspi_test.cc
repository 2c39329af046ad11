#include "ggk/solvers/lspi.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/tabular_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/policy_metrics.h"
#include "testing/dense_copy_basis.h"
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

// The sparse path end to end: LSPI on a sparse basis (tabular with pairs never sampled, and
// compact-support GGK with the shift extension) gives the weights, policy and iteration count of
// LSPI on a dense copy of the same basis with the dense minimum-norm solver, to 1e-9.
TEST(Lspi, SparseBasesGiveTheWeightsOfTheDensePath) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  Rng rng(8);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 6;
  protocol.walk_length = 60;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const EstimatedModel model(samples, maze.num_states(), 4);
  GeodesicGaussianBasis::Options ggk;
  ggk.sigma = 2.0;
  ggk.support = 3.0;
  const std::vector<std::pair<std::shared_ptr<const StateBasis>, ActionExtension>> cases = {
      {std::make_shared<TabularBasis>(maze.num_states()), ActionExtension::kCopy},
      {std::make_shared<GeodesicGaussianBasis>(BuildSampleGraph(samples, maze),
                                               std::vector<StateId>{maze.goals()[0], 5, 14, 30, 40},
                                               ggk),
       ActionExtension::kShift}};
  for (const auto& [sparse, extension] : cases) {
    const auto dense = std::make_shared<testing::DenseCopyBasis>(*sparse);
    for (LstdForm form : {LstdForm::kFixedPoint, LstdForm::kBellmanResidual}) {
      Lspi::Options reference_options;
      reference_options.lstd.solver = LinearSolverType::kDenseQr;
      reference_options.lstd.form = form;
      Lspi::Summary reference_summary;
      const Lspi::Result reference = Lspi(reference_options)
                                         .Run(StateActionBasis(dense, 4, extension, &model),
                                              samples, maze, 0.9, &reference_summary);
      for (LinearSolverType solver :
           {LinearSolverType::kAuto, LinearSolverType::kSparseLu, LinearSolverType::kSparseQr}) {
        Lspi::Options options = reference_options;
        options.lstd.solver = solver;
        Lspi::Summary summary;
        const Lspi::Result result = Lspi(options).Run(
            StateActionBasis(sparse, 4, extension, &model), samples, maze, 0.9, &summary);
        const std::string what =
            ToString(sparse->type()) + " " + ToString(form) + " " + ToString(solver);
        EXPECT_EQ(summary.iterations, reference_summary.iterations) << what;
        EXPECT_LT((result.weights - reference.weights).cwiseAbs().maxCoeff(), 1e-9) << what;
        EXPECT_EQ(result.policy, reference.policy) << what;
        EXPECT_NE(summary.history.back().lstd.solver, LinearSolverType::kDenseQr) << what;
      }
    }
  }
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
