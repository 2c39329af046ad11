#include "ggk/core/random_walk_sampler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/domains/grid_world.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

RandomWalkSampler::Options Protocol(int walks, int length) {
  RandomWalkSampler::Options options;
  options.num_walks = walks;
  options.walk_length = length;
  return options;
}

TEST(RandomWalkSampler, IsDeterministicPerSeed) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const RandomWalkSampler sampler(Protocol(20, 300));
  Rng a = Rng::ForStream(1, 0, StreamPurpose::kSampling);
  Rng b = Rng::ForStream(1, 0, StreamPurpose::kSampling);
  Rng c = Rng::ForStream(2, 0, StreamPurpose::kSampling);
  const SampleSet first = sampler.Sample(maze, a);
  EXPECT_EQ(first, sampler.Sample(maze, b));
  EXPECT_NE(first, sampler.Sample(maze, c));
  EXPECT_EQ(first.size(), 20u * 300u);
}

TEST(RandomWalkSampler, EverySampleIsATransitionOfTheTrueModel) {
  for (auto convention : {GoalConvention::kAbsorbing, GoalConvention::kContinuing}) {
    GridWorld::Options options;
    options.goal_convention = convention;
    const GridWorld maze = GridWorld::FromFile(testing::MazePath("three_room"), options);
    const Mdp mdp = maze.TrueMdp(0.9);
    Rng rng(5);
    const SampleSet samples = RandomWalkSampler(Protocol(10, 500)).Sample(maze, rng);
    int absorbing = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& x = samples[i];
      ASSERT_TRUE(mdp.is_allowed(x.s, x.a)) << "sample " << i;
      EXPECT_EQ(mdp.transitions(x.a).coeff(x.s, x.s_next), 1.0);
      EXPECT_EQ(mdp.reward(x.s, x.a), x.r);
      EXPECT_EQ(x.absorbing, convention == GoalConvention::kAbsorbing && maze.IsGoal(x.s_next));
      absorbing += x.absorbing;
      // A series continues from s_next unless the step was absorbing or the series ended.
      const bool series_ends = (i + 1) % 500 == 0;
      if (i + 1 < samples.size() && !series_ends) {
        if (x.absorbing) {
          EXPECT_FALSE(maze.IsGoal(samples[i + 1].s));
        } else {
          EXPECT_EQ(samples[i + 1].s, x.s_next);
        }
      }
    }
    if (convention == GoalConvention::kAbsorbing) {
      EXPECT_GT(absorbing, 0);
    }
  }
}

TEST(RandomWalkSampler, StartsAreUniformOverNonGoalStates) {
  // Starts of 4000 one-step walks on a 2 x 2 maze: three non-goal cells, each about a third.
  const GridWorld maze = GridWorld::FromString(".G\n..\n", "tiny");
  Rng rng(3);
  const SampleSet samples = RandomWalkSampler(Protocol(3000, 1)).Sample(maze, rng);
  std::vector<int> counts(4, 0);
  for (const Sample& x : samples) ++counts[x.s];
  EXPECT_EQ(counts[maze.goals()[0]], 0);
  for (StateId s = 0; s < 4; ++s) {
    if (!maze.IsGoal(s)) {
      EXPECT_NEAR(counts[s], 1000, 120) << "state " << s;  // ~4.4 sd
    }
  }
}

TEST(RandomWalkSampler, RejectsInvalidOptions) {
  EXPECT_THROW(RandomWalkSampler(Protocol(0, 10)), InvalidArgument);
  try {
    RandomWalkSampler sampler(Protocol(1, -3));
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("walk_length = -3 must be an integer from 1 to 100000000"));
  }
}

}  // namespace
}  // namespace ggk
