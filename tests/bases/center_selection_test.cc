#include "ggk/bases/center_selection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/shortest_path_engine.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

class Centers : public ::testing::Test {
 protected:
  GridWorld maze_ = GridWorld::FromFile(testing::MazePath("sutton"));
  Graph graph_ = BuildGridGraph(maze_);
};

TEST_F(Centers, GoalsPlusUniformPutsTheGoalFirstAndDrawsDistinctOthers) {
  CenterOptions options;
  options.num_centers = 10;
  Rng rng(1);
  const std::vector<StateId> centers = SelectCenters(options, maze_, graph_, rng);
  ASSERT_EQ(centers.size(), 10u);
  EXPECT_EQ(centers[0], maze_.goals()[0]);
  EXPECT_EQ(std::set<StateId>(centers.begin(), centers.end()).size(), 10u);
  Rng again(1);
  EXPECT_EQ(SelectCenters(options, maze_, graph_, again), centers);  // one seed, one choice
}

TEST_F(Centers, UniformDrawsEveryStateEquallyOften) {
  CenterOptions options;
  options.strategy = CenterStrategyFromString("uniform");
  options.num_centers = 5;
  Rng rng(2);
  std::vector<int> counts(maze_.num_states(), 0);
  const int trials = 4700;
  for (int t = 0; t < trials; ++t) {
    for (StateId c : SelectCenters(options, maze_, graph_, rng)) ++counts[c];
  }
  // Each state is chosen with probability 5/47: expected 500, sd about 21.
  for (int c : counts) EXPECT_NEAR(c, 500, 110);
}

TEST_F(Centers, EvenlySpacedIsFarthestPointSampling) {
  CenterOptions options;
  options.strategy = CenterStrategy::kEvenlySpaced;
  options.num_centers = 6;
  Rng rng(3);
  const std::vector<StateId> centers = SelectCenters(options, maze_, graph_, rng);
  ASSERT_EQ(centers.size(), 6u);
  EXPECT_EQ(centers[0], maze_.goals()[0]);
  // Brute-force oracle: each next center maximises the distance to the chosen ones.
  auto engine = ShortestPathEngine::Create(graph_, ShortestPathEngine::Options());
  std::vector<NodeId> all(graph_.num_nodes());
  for (NodeId v = 0; v < graph_.num_nodes(); ++v) all[v] = v;
  const DistanceTable d = engine->ManyToAll(all);
  for (std::size_t k = 1; k < centers.size(); ++k) {
    auto nearest = [&](NodeId v) {
      double best = kUnreachable;
      for (std::size_t i = 0; i < k; ++i) best = std::min(best, d.at(centers[i], v));
      return best;
    };
    double farthest = 0.0;
    for (NodeId v = 0; v < graph_.num_nodes(); ++v) farthest = std::max(farthest, nearest(v));
    EXPECT_EQ(nearest(centers[k]), farthest) << "center " << k;
  }
}

// goals-farthest on a maze with three goals: the goals first, then each center maximises the
// distance to all chosen ones (brute-force oracle over a full distance table).
TEST(CentersGoalsFarthest, StartsFromEveryGoalThenFarthestPoint) {
  const GridWorld maze = GridWorld::FromString(
      "G.......#.......\n"
      "........#.......\n"
      "...............G\n"
      "........#.......\n"
      "G.......#.......\n",
      "three goals");
  const Graph graph = BuildGridGraph(maze);
  CenterOptions options;
  options.strategy = CenterStrategyFromString("goals-farthest");
  options.num_centers = 8;
  Rng rng(4);
  const std::vector<StateId> centers = SelectCenters(options, maze, graph, rng);
  ASSERT_EQ(centers.size(), 8u);
  const auto goals = maze.goals();
  EXPECT_EQ(std::vector<StateId>(centers.begin(), centers.begin() + 3),
            std::vector<StateId>(goals.begin(), goals.end()));
  auto engine = ShortestPathEngine::Create(graph, ShortestPathEngine::Options());
  std::vector<NodeId> all(graph.num_nodes());
  for (NodeId v = 0; v < graph.num_nodes(); ++v) all[v] = v;
  const DistanceTable d = engine->ManyToAll(all);
  for (std::size_t k = 3; k < centers.size(); ++k) {
    auto nearest = [&](NodeId v) {
      double best = kUnreachable;
      for (std::size_t i = 0; i < k; ++i) best = std::min(best, d.at(centers[i], v));
      return best;
    };
    double farthest = 0.0;
    for (NodeId v = 0; v < graph.num_nodes(); ++v) farthest = std::max(farthest, nearest(v));
    EXPECT_EQ(nearest(centers[k]), farthest) << "center " << k;
  }
  // Fewer centers than goals: p of the goals.
  options.num_centers = 2;
  const std::vector<StateId> two = SelectCenters(options, maze, graph, rng);
  ASSERT_EQ(two.size(), 2u);
  for (StateId c : two) EXPECT_TRUE(maze.IsGoal(c));
}

TEST_F(Centers, ExplicitListIsValidated) {
  CenterOptions options;
  options.strategy = CenterStrategy::kExplicit;
  options.num_centers = 0;
  options.centers = {4, 2, 9};
  Rng rng(1);
  EXPECT_EQ(SelectCenters(options, maze_, graph_, rng), options.centers);
  options.centers = {4, 2, 4};
  EXPECT_THAT([&] { SelectCenters(options, maze_, graph_, rng); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("center 4 appears twice")));
  options.centers = {4, 47};
  EXPECT_THAT([&] { SelectCenters(options, maze_, graph_, rng); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("explicit center 47 (position 1) is outside [0, 47)")));
  options.centers = {1, 2};
  options.num_centers = 3;
  EXPECT_THAT([&] { SelectCenters(options, maze_, graph_, rng); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("2 explicit centers given but 3 kernels")));
}

// Fewer centers than goals: every center is a goal, distinct, and each goal is drawn about equally
// often (the uniform draw of section 6.1's "all kernels at the goal states").
TEST_F(Centers, FewerCentersThanGoalsAreDrawnFromTheGoals) {
  const GridWorld three_goals = GridWorld::FromString("G..\n.G.\n..G\n", "three goals");
  const Graph graph = BuildGridGraph(three_goals);
  CenterOptions options;
  options.num_centers = 2;
  Rng rng(7);
  std::map<StateId, int> drawn;
  constexpr int kDraws = 3000;
  for (int i = 0; i < kDraws; ++i) {
    const std::vector<StateId> centers = SelectCenters(options, three_goals, graph, rng);
    ASSERT_EQ(centers.size(), 2u);
    EXPECT_NE(centers[0], centers[1]);
    for (StateId c : centers) {
      EXPECT_TRUE(three_goals.IsGoal(c));
      ++drawn[c];
    }
  }
  ASSERT_EQ(drawn.size(), 3u);
  // Each goal is in a draw with probability 2/3: 2000 of 3000, standard deviation 25.8.
  for (const auto& [goal, count] : drawn) EXPECT_NEAR(count, 2000, 5 * 25.8) << goal;
}

TEST_F(Centers, RejectsTooManyOrTooFewCenters) {
  CenterOptions options;
  options.num_centers = 48;
  Rng rng(1);
  EXPECT_THAT([&] { SelectCenters(options, maze_, graph_, rng); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("p = 48 exceeds the 47 states")));
  options.num_centers = 0;
  EXPECT_THROW(SelectCenters(options, maze_, graph_, rng), InvalidArgument);
  EXPECT_THROW(CenterStrategyFromString("grid"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
