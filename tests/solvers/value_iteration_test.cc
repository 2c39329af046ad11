#include "ggk/solvers/value_iteration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

struct Case {
  std::string maze;
  GoalConvention convention;
  ValueIterationSweep sweep;
  friend void PrintTo(const Case& c, std::ostream* os) {
    *os << c.maze << "/" << ToString(c.convention) << "/" << ToString(c.sweep);
  }
};

class ValueIterationOnMazes : public ::testing::TestWithParam<Case> {};

TEST_P(ValueIterationOnMazes, MatchesTheClosedForm) {
  const Case c = GetParam();
  GridWorld::Options options;
  options.goal_convention = c.convention;
  const GridWorld maze = GridWorld::FromFile(testing::MazePath(c.maze), options);
  const Mdp mdp = maze.TrueMdp(0.9);
  ValueIteration::Options vi;
  vi.sweep = c.sweep;
  ExactSolverSummary summary;
  const ExactSolution solution = ValueIteration(vi).Solve(mdp, &summary);
  EXPECT_TRUE(summary.converged) << summary.message;
  const Eigen::VectorXd expected = testing::ClosedFormValues(maze, 0.9);
  EXPECT_LT((solution.v - expected).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT(BellmanResidual(mdp, solution.v), 1e-9);
  // The greedy policy moves one step closer to the goal from every non-goal state.
  const auto d = maze.DistanceToGoal();
  for (StateId s = 0; s < maze.num_states(); ++s) {
    if (maze.IsGoal(s)) continue;
    ASSERT_NE(solution.policy[s], kNoAction);
    EXPECT_EQ(d[maze.Successor(s, solution.policy[s])], d[s] - 1) << "state " << s;
  }
}

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const char* maze : {"two_room", "sutton", "three_room"}) {
    for (auto convention : {GoalConvention::kAbsorbing, GoalConvention::kContinuing}) {
      for (auto sweep : {ValueIterationSweep::kJacobi, ValueIterationSweep::kGaussSeidel,
                         ValueIterationSweep::kGaussSeidelRewardOrder}) {
        cases.push_back({maze, convention, sweep});
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllMazes, ValueIterationOnMazes, ::testing::ValuesIn(AllCases()),
                         [](const auto& param_info) {
                           std::string name = param_info.param.maze + "_" +
                                              ToString(param_info.param.convention) + "_" +
                                              ToString(param_info.param.sweep);
                           for (char& ch : name) {
                             if (ch == '-') ch = '_';
                           }
                           return name;
                         });

TEST(ValueIteration, RewardOrderNeedsFewSweepsOnAbsorbingMazes) {
  // Values flow from the goal in one sweep; the second sweep confirms that nothing changes.
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("two_room"));
  ExactSolverSummary summary;
  ValueIteration(ValueIteration::Options()).Solve(maze.TrueMdp(0.9), &summary);
  EXPECT_EQ(summary.iterations, 2);
  EXPECT_EQ(summary.residual, 0.0);
}

TEST(ValueIteration, ReportsTheIterationCap) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  ValueIteration::Options options;
  options.sweep = ValueIterationSweep::kJacobi;
  options.max_iterations = 3;
  ExactSolverSummary summary;
  ValueIteration(options).Solve(maze.TrueMdp(0.9), &summary);
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.iterations, 3);
  EXPECT_THAT(summary.message, ::testing::HasSubstr("cap of 3 sweeps"));
}

TEST(ValueIteration, RejectsInvalidOptions) {
  ValueIteration::Options options;
  options.tolerance = 0.0;
  EXPECT_THROW(ValueIteration{options}, InvalidArgument);
  options.tolerance = 1e-9;
  options.max_iterations = 0;
  EXPECT_THROW(ValueIteration{options}, InvalidArgument);
  EXPECT_THROW(ValueIterationSweepFromString("random"), InvalidArgument);
  EXPECT_EQ(ValueIterationSweepFromString("jacobi"), ValueIterationSweep::kJacobi);
}

// Issue 31, item 7: --tolerance 1e300 stopped Jacobi after one sweep and wrote V* = 0 where the
// value is 0.254, reported converged. A tolerance whose error bound exceeds 1% of the values'
// scale is refused; one within it meets its bound against the closed form.
TEST(ValueIteration, RefusesATolerancePastTheRewardsScaleAndMeetsItsBoundWithin) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const double gamma = 0.9;
  const Mdp mdp = maze.TrueMdp(gamma);
  const Eigen::VectorXd expected = testing::ClosedFormValues(maze, gamma);
  ValueIteration::Options options;
  options.sweep = ValueIterationSweep::kJacobi;
  options.tolerance = 1e300;
  EXPECT_THAT([&] { ValueIteration(options).Solve(mdp); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("tolerance 1e+300 is too coarse for rewards up to 1")));
  // The largest accepted tolerance: 0.01 x max|r| / gamma.
  options.tolerance = kMaxValueError / gamma;
  ExactSolverSummary summary;
  const ExactSolution coarse = ValueIteration(options).Solve(mdp, &summary);
  EXPECT_TRUE(summary.converged);
  EXPECT_LE((coarse.v - expected).lpNorm<Eigen::Infinity>(),
            options.tolerance * gamma / (1 - gamma) + 1e-12);
  options.tolerance *= 1.5;
  EXPECT_THROW(ValueIteration(options).Solve(mdp), InvalidArgument);
}

// A model without a reward (every state a goal under the absorbing convention, so no allowed
// action) has V* = 0 exactly; the rule above has no scale to apply and must not refuse it.
TEST(ValueIteration, SolvesAModelWithoutRewardsAtAnyTolerance) {
  const GridWorld maze = GridWorld::FromString("GG\nGG\n", "all-goals");
  const Mdp mdp = maze.TrueMdp(0.9);
  ValueIteration::Options options;
  options.tolerance = 1e-12;
  ExactSolverSummary summary;
  const ExactSolution solution = ValueIteration(options).Solve(mdp, &summary);
  EXPECT_TRUE(summary.converged);
  EXPECT_EQ(solution.v.lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace
}  // namespace ggk
