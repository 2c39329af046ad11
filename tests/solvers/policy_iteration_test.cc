#include "ggk/solvers/policy_iteration.h"

#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/solvers/value_iteration.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

TEST(PolicyIteration, MatchesTheClosedFormOnTheMazes) {
  for (const char* name : {"two_room", "sutton", "three_room"}) {
    for (auto convention : {GoalConvention::kAbsorbing, GoalConvention::kContinuing}) {
      GridWorld::Options options;
      options.goal_convention = convention;
      const GridWorld maze = GridWorld::FromFile(testing::MazePath(name), options);
      ExactSolverSummary summary;
      const ExactSolution pi =
          PolicyIteration(PolicyIteration::Options()).Solve(maze.TrueMdp(0.9), &summary);
      EXPECT_TRUE(summary.converged) << name;
      EXPECT_LT((pi.v - testing::ClosedFormValues(maze, 0.9)).lpNorm<Eigen::Infinity>(), 1e-9)
          << name << " " << ToString(convention);
    }
  }
}

// VI and PI are independent algorithms; each is the other's oracle, and both must satisfy the
// Bellman optimality equation.
TEST(PolicyIteration, AgreesWithValueIterationOnRandomMdps) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Rng sizes(seed * 7919);
    const int n = 2 + static_cast<int>(sizes.UniformInt(40));
    const int m = 1 + static_cast<int>(sizes.UniformInt(4));
    const double gamma = 0.5 + 0.45 * sizes.UniformDouble();
    const Mdp mdp = testing::RandomMdp(seed, n, m, gamma);
    ExactSolverSummary vi_summary;
    ExactSolverSummary pi_summary;
    const ExactSolution vi = ValueIteration(ValueIteration::Options()).Solve(mdp, &vi_summary);
    const ExactSolution pi = PolicyIteration(PolicyIteration::Options()).Solve(mdp, &pi_summary);
    ASSERT_TRUE(vi_summary.converged) << "seed " << seed;
    ASSERT_TRUE(pi_summary.converged) << "seed " << seed;
    EXPECT_LT((vi.v - pi.v).lpNorm<Eigen::Infinity>(), 1e-9) << "seed " << seed;
    EXPECT_EQ(vi.policy, pi.policy) << "seed " << seed;
    EXPECT_LT(BellmanResidual(mdp, vi.v), 1e-9) << "seed " << seed;
    EXPECT_LT(BellmanResidual(mdp, pi.v), 1e-9) << "seed " << seed;
    // Jacobi VI is a third, textbook implementation.
    ValueIteration::Options jacobi;
    jacobi.sweep = ValueIterationSweep::kJacobi;
    EXPECT_LT((ValueIteration(jacobi).Solve(mdp).v - pi.v).lpNorm<Eigen::Infinity>(), 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(SolveExactly, DispatchesOnTheMethod) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const Mdp mdp = maze.TrueMdp(0.9);
  ExactSolverOptions options;
  options.method = ExactMethodFromString("pi");
  ExactSolverSummary summary;
  const ExactSolution pi = SolveExactly(mdp, options, &summary);
  EXPECT_NE(summary.message.find("policy iteration"), std::string::npos);
  options.method = ExactMethodFromString("vi");
  const ExactSolution vi = SolveExactly(mdp, options, &summary);
  EXPECT_NE(summary.message.find("value iteration"), std::string::npos);
  EXPECT_EQ(vi.policy, pi.policy);
  EXPECT_THROW(ExactMethodFromString("lp"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
