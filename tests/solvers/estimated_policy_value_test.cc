#include "ggk/solvers/estimated_policy_value.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/merged_transitions.h"
#include "ggk/core/random.h"
#include "ggk/domains/grid_world.h"
#include "testing/policy_oracles.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// Full coverage and a random policy over the allowed actions.
struct Coverage {
  SampleSet samples;
  std::vector<ActionId> policy;
};

Coverage Cover(const GridWorld& maze, std::uint64_t seed) {
  Rng rng = Rng::ForStream(seed, 1, StreamPurpose::kSampling);
  std::vector<ActionId> policy(static_cast<std::size_t>(maze.num_states()), 0);
  for (StateId s = 0; s < maze.num_states(); ++s) {
    std::vector<ActionId> allowed;
    for (ActionId a = 0; a < maze.num_actions(); ++a) {
      if (maze.IsAllowed(s, a)) allowed.push_back(a);
    }
    if (!allowed.empty()) policy[s] = allowed[rng.UniformInt(allowed.size())];
  }
  return {testing::FullCoverage(maze, seed), policy};
}

TEST(EstimatedPolicyValue, EqualsTheTrueValueWhenTheSamplesCoverTheModel) {
  for (const std::string name : {"sutton", "three_room"}) {
    const GridWorld maze = GridWorld::FromFile(testing::MazePath(name));
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Coverage c = Cover(maze, seed);
      const EstimatedPolicyValue v = EstimatedPolicyValue::Of(MergedTransitions::Of(c.samples),
                                                              maze.num_states(), c.policy, 0.9);
      const Eigen::VectorXd truth = testing::TruePolicyValue(maze, c.policy, 0.9);
      EXPECT_LT((v.values - truth).cwiseAbs().maxCoeff(), 1e-8) << name << " seed " << seed;
      EXPECT_EQ(v.unsampled_choices, 0);
    }
  }
}

TEST(EstimatedPolicyValue, AveragesRepeatedSamplesAndGivesUnsampledChoicesNoValue) {
  // A chain 0 -> 1 -> 2 (goal, absorbing, reward 1) sampled twice, and state 3 whose chosen
  // action was never sampled.
  const SampleSet samples({{0, 0, 0.0, 1, false},
                           {0, 0, 0.0, 1, false},
                           {1, 0, 1.0, 2, true},
                           {1, 0, 0.0, 0, false},  // the same pair once more, elsewhere
                           {3, 1, 0.0, 0, false}});
  const EstimatedPolicyValue v =
      EstimatedPolicyValue::Of(MergedTransitions::Of(samples), 4, std::vector<ActionId>{0, 0, 0, 0},
                               0.5, /*tolerance=*/1e-14);
  // V(1) = 0.5 (1 + 0) + 0.5 (0 + 0.5 V(0)), V(0) = 0.5 V(1): V(1) = 0.5 / (1 - 0.125).
  const double v1 = 0.5 / (1.0 - 0.125);
  EXPECT_NEAR(v.values[1], v1, 1e-12);
  EXPECT_NEAR(v.values[0], 0.5 * v1, 1e-12);
  EXPECT_EQ(v.values[2], 0.0);
  EXPECT_EQ(v.values[3], 0.0);
  EXPECT_EQ(v.unsampled_choices, 1);
  // The mean over the sampled states 0, 1 and 3.
  EXPECT_NEAR(v.mean, (v.values[0] + v.values[1]) / 3.0, 1e-12);
}

TEST(EstimatedPolicyValue, RejectsBadArguments) {
  const SampleSet samples({{0, 0, 1.0, 1, true}});
  const MergedTransitions merged = MergedTransitions::Of(samples);
  EXPECT_THROW(EstimatedPolicyValue::Of(merged, 2, std::vector<ActionId>{0, 0}, 1.0),
               InvalidArgument);
  EXPECT_THROW(EstimatedPolicyValue::Of(merged, 2, std::vector<ActionId>{0}, 0.9), InvalidArgument);
  EXPECT_THROW(EstimatedPolicyValue::Of(merged, 1, std::vector<ActionId>{0}, 0.9), InvalidArgument);
}

}  // namespace
}  // namespace ggk
