#include "ggk/bases/center_selection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "ggk/core/error.h"
#include "ggk/graph/grid_graph.h"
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

TEST_F(Centers, RejectsTooManyOrTooFewCenters) {
  CenterOptions options;
  options.num_centers = 48;
  Rng rng(1);
  EXPECT_THAT([&] { SelectCenters(options, maze_, graph_, rng); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("p = 48 exceeds the 47 states")));
  const GridWorld two_goals = GridWorld::FromString("G..\n..G\n", "two goals");
  options.num_centers = 1;
  EXPECT_THAT([&] { SelectCenters(options, two_goals, BuildGridGraph(two_goals), rng); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("each of the 2 goals, so p = 1 is too small")));
  options.num_centers = 0;
  EXPECT_THROW(SelectCenters(options, maze_, graph_, rng), InvalidArgument);
  EXPECT_THROW(CenterStrategyFromString("grid"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
