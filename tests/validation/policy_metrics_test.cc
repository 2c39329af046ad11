#include "ggk/validation/policy_metrics.h"

#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/domains/noisy_domain.h"
#include "ggk/solvers/exact_solver.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

TEST(EvaluatePolicy, TheExactSolutionScoresPerfectly) {
  for (auto convention : {GoalConvention::kAbsorbing, GoalConvention::kContinuing}) {
    GridWorld::Options options;
    options.goal_convention = convention;
    const GridWorld maze = GridWorld::FromFile(testing::MazePath("three_room"), options);
    const ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
    const PolicyMetrics m = EvaluatePolicy(maze, exact, exact.q, exact.policy);
    EXPECT_EQ(m.fraction_optimal, 1.0);
    EXPECT_EQ(m.fraction_locally_optimal, 1.0);
    EXPECT_LT(m.mse, 1e-20);
    EXPECT_EQ(m.num_states, 91);
  }
}

TEST(EvaluatePolicy, OnANoisyMazeScoresTheShortestPathPolicyAgainstTheNoiseFreeMoves) {
  auto maze = std::make_unique<GridWorld>(GridWorld::FromFile(testing::MazePath("three_room")));
  const ExactSolution clean = SolveExactly(maze->TrueMdp(0.9), ExactSolverOptions());
  const NoisyDomain noisy(std::move(maze), {0.2, 0.01});
  const ExactSolution exact = SolveExactly(noisy.TrueMdp(0.9), ExactSolverOptions());
  // The noise-free optimal policy is the shortest-path policy: fraction_optimal 1 on the noisy
  // maze too; fraction_locally_optimal is the share of its actions that stay optimal under noise,
  // counted here against Q* of the noisy model directly.
  const PolicyMetrics m = EvaluatePolicy(noisy, exact, clean.q, clean.policy);
  EXPECT_EQ(m.fraction_optimal, 1.0);
  int locally = 0;
  for (StateId s = 0; s < noisy.num_states(); ++s) {
    if (noisy.IsGoal(s)) continue;
    const ActionId a = clean.policy[s];
    locally += exact.q(s, a) >= exact.v[s] - 1e-9 * std::max(1.0, std::abs(exact.v[s]));
  }
  EXPECT_DOUBLE_EQ(m.fraction_locally_optimal, static_cast<double>(locally) / m.num_states);
  // The noisy model's own optimal policy is locally optimal everywhere.
  const PolicyMetrics own = EvaluatePolicy(noisy, exact, exact.q, exact.policy);
  EXPECT_EQ(own.fraction_locally_optimal, 1.0);
}

TEST(EvaluatePolicy, CountsRollOutsAndLocalActionsByHand) {
  // Corridor . . . G: d = 3, 2, 1. Break the policy at the far end only.
  const GridWorld maze = GridWorld::FromString("...G\n", "corridor");
  const ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
  std::vector<ActionId> policy = exact.policy;
  policy[0] = GridWorld::kRight;
  policy[1] = GridWorld::kLeft;  // 1 steps back: from 0 and 1 the goal is never reached
  Eigen::MatrixXd q = exact.q;
  q(1, GridWorld::kLeft) = 5.0;  // V-hat(1) = 5
  const PolicyMetrics m = EvaluatePolicy(maze, exact, q, policy);
  EXPECT_DOUBLE_EQ(m.fraction_optimal, 1.0 / 3);          // only state 2
  EXPECT_DOUBLE_EQ(m.fraction_locally_optimal, 2.0 / 3);  // states 0 and 2
  EXPECT_DOUBLE_EQ(m.mse, (5.0 - exact.v[1]) * (5.0 - exact.v[1]) / 3);
  // The per-state lists behind the two fractions.
  EXPECT_EQ(m.not_optimal, (std::vector<StateId>{0, 1}));
  EXPECT_EQ(m.not_locally_optimal, (std::vector<StateId>{1}));
  EXPECT_EQ(m.fraction_optimal_ceiling, 1.0);
}

TEST(EvaluatePolicy, StatesCutOffFromEveryGoalLowerTheCeiling) {
  // The goal's 3 x 2 room (5 scored states) and a walled-off column of 3 states: even the exact
  // policy scores 5 / 8, which is the ceiling; every action is optimal in the cut-off states.
  const GridWorld maze = GridWorld::FromString("G.#.\n..#.\n..#.\n", "split");
  const ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
  const PolicyMetrics m = EvaluatePolicy(maze, exact, exact.q, exact.policy);
  EXPECT_EQ(m.num_states, 8);
  EXPECT_DOUBLE_EQ(m.fraction_optimal_ceiling, 5.0 / 8);
  EXPECT_DOUBLE_EQ(m.fraction_optimal, m.fraction_optimal_ceiling);
  EXPECT_EQ(m.fraction_locally_optimal, 1.0);
  EXPECT_TRUE(m.not_locally_optimal.empty());
  const auto distance = maze.DistanceToGoal();
  std::vector<StateId> cut_off;
  for (StateId s = 0; s < maze.num_states(); ++s) {
    if (distance[s] < 0) cut_off.push_back(s);
  }
  EXPECT_EQ(m.not_optimal, cut_off);
  EXPECT_EQ(cut_off.size(), 3u);
}

TEST(EvaluatePolicy, RejectsNaNAndSizeMismatch) {
  const GridWorld maze = GridWorld::FromString("..G\n", "corridor");
  const ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
  Eigen::MatrixXd q = exact.q;
  q(0, GridWorld::kRight) = std::nan("");
  EXPECT_THROW(EvaluatePolicy(maze, exact, q, exact.policy), NumericalError);
  EXPECT_THROW(EvaluatePolicy(maze, exact, exact.q, {0}), InvalidArgument);
}

}  // namespace
}  // namespace ggk
