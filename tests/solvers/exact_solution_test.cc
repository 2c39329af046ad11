#include "ggk/solvers/exact_solution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ggk/core/error.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

TEST(ComputeQ, IsRewardPlusDiscountedNextValueAndMinusInfinityWhenDisallowed) {
  const GridWorld maze = GridWorld::FromString("..G\n", "corridor");
  const Mdp mdp = maze.TrueMdp(0.5);
  const Eigen::VectorXd v = Eigen::Vector3d(0.25, 1.0, 0.0);
  const Eigen::MatrixXd q = ComputeQ(mdp, v);
  EXPECT_EQ(q(0, GridWorld::kRight), 0.5 * 1.0);
  EXPECT_EQ(q(1, GridWorld::kRight), 1.0);
  EXPECT_EQ(q(1, GridWorld::kLeft), 0.5 * 0.25);
  EXPECT_TRUE(std::isinf(q(0, GridWorld::kUp)) && q(0, GridWorld::kUp) < 0);
  EXPECT_THROW(ComputeQ(mdp, Eigen::VectorXd::Zero(2)), InvalidArgument);
}

TEST(GreedyPolicy, BreaksTiesTowardTheLowestAllowedAction) {
  const GridWorld maze = GridWorld::FromString("...\n...\n..G\n", "box");
  const Mdp mdp = maze.TrueMdp(0.9);
  // All-zero Q: every state takes its lowest-index allowed action; the goal has none.
  const std::vector<ActionId> policy = GreedyPolicy(mdp, Eigen::MatrixXd::Zero(9, 4));
  for (StateId s = 0; s < 9; ++s) {
    const std::vector<ActionId> allowed = maze.AllowedActions(s);
    EXPECT_EQ(policy[s], allowed.empty() ? kNoAction : allowed.front()) << "state " << s;
  }
  // Values within the tie tolerance count as tied.
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(9, 4);
  const StateId centre = maze.StateAt(2, 2);
  q(centre, GridWorld::kRight) = 1.0;
  q(centre, GridWorld::kLeft) = 1.0 - 1e-12;
  EXPECT_EQ(GreedyPolicy(mdp, q)[centre], GridWorld::kLeft);
  EXPECT_EQ(GreedyPolicy(mdp, q, 0.0)[centre], GridWorld::kRight);
}

TEST(BellmanResidual, IsZeroAtTheClosedFormAndPositiveElsewhere) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const Mdp mdp = maze.TrueMdp(0.9);
  const Eigen::VectorXd v = testing::ClosedFormValues(maze, 0.9);
  EXPECT_LT(BellmanResidual(mdp, v), 1e-15);
  Eigen::VectorXd perturbed = v;
  perturbed[3] += 0.01;
  EXPECT_NEAR(BellmanResidual(mdp, perturbed), 0.01, 1e-12);
}

}  // namespace
}  // namespace ggk
