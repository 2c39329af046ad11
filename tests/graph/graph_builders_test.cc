// Tests of the graph builders: sample graphs, grid graphs, random grids and kNN graphs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/knn_graph.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/graph/shortest_path_engine.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

TEST(BuildSampleGraph, HasAnEdgeExactlyForEveryObservedTransition) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  Rng rng(3);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 5;
  protocol.walk_length = 40;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const Graph undirected = BuildSampleGraph(samples, maze);
  SampleGraphOptions directed_options;
  directed_options.directed = true;
  const Graph directed = BuildSampleGraph(samples, maze, directed_options);
  EXPECT_EQ(undirected.num_nodes(), 47u);
  std::set<std::pair<NodeId, NodeId>> observed;
  for (const Sample& x : samples)
    observed.insert({static_cast<NodeId>(x.s), static_cast<NodeId>(x.s_next)});
  std::set<std::pair<NodeId, NodeId>> arcs;
  for (const Arc& a : directed.arcs()) {
    arcs.insert({a.tail, a.head});
    EXPECT_EQ(a.weight, 1.0);
  }
  EXPECT_EQ(arcs, observed);
  EXPECT_TRUE(undirected.is_symmetric());
  for (const auto& [s, t] : observed) {
    const auto heads = undirected.Neighbors(t);
    EXPECT_NE(std::find(heads.begin(), heads.end(), s), heads.end());
  }
}

TEST(BuildSampleGraph, EuclideanWeightsAreCoordinateDistances) {
  const GridWorld maze = GridWorld::FromString("..G\n...\n", "tiny");
  SampleSet samples;
  samples.push_back({0, GridWorld::kRight, 0.0, 1, false});
  SampleGraphOptions options;
  options.weights = EdgeWeightsFromString("euclidean");
  const Graph g = BuildSampleGraph(samples, maze, options);
  EXPECT_EQ(g.Weights(0)[0], 1.0);
  samples.push_back({0, GridWorld::kUp, 0.0, 1, false});  // disallowed: up from the top row
  EXPECT_THROW(BuildSampleGraph(samples, maze), InvalidArgument);
}

TEST(BuildGridGraph, DistancesEqualTheMazeBfs) {
  for (const char* name : {"two_room", "sutton", "three_room"}) {
    const GridWorld maze = GridWorld::FromFile(testing::MazePath(name));
    const Graph graph = BuildGridGraph(maze);
    ShortestPathEngine::Options options;
    options.algorithm = ShortestPathAlgorithm::kBfs;
    auto engine = ShortestPathEngine::Create(graph, options);
    const std::vector<NodeId> goal = {static_cast<NodeId>(maze.goals()[0])};
    const DistanceTable table = engine->ManyToAll(goal);
    for (StateId s = 0; s < maze.num_states(); ++s) {
      EXPECT_EQ(table.at(0, s), maze.DistanceToGoal()[s]) << name << " state " << s;
    }
  }
}

TEST(GenerateRandomGridGraph, IsConnectedSymmetricAndDeterministic) {
  RandomGridGraphOptions options;
  options.maze.width = 50;
  options.maze.height = 40;
  options.maze.wall_probability = 0.2;
  options.weights = GridWeights::kRandomInteger;
  const Graph g = GenerateRandomGridGraph(options);
  EXPECT_EQ(g, GenerateRandomGridGraph(options));
  EXPECT_TRUE(g.is_symmetric());
  for (double w : g.weights()) {
    EXPECT_GE(w, 1.0);
    EXPECT_LE(w, 100.0);
    EXPECT_EQ(w, std::floor(w));
  }
  auto engine = ShortestPathEngine::Create(g, ShortestPathEngine::Options());
  const std::vector<NodeId> source = {0};
  const DistanceTable table = engine->ManyToAll(source);
  for (double d : table.Row(0)) EXPECT_LT(d, kUnreachable);
}

TEST(GenerateKnnGraph, MatchesBruteForceNeighbours) {
  for (int dimension : {1, 3, 8}) {
    KnnGraphOptions options;
    options.num_points = 300;
    options.dimension = dimension;
    options.k = 5;
    std::vector<double> points;
    const Graph g = GenerateKnnGraph(options, &points);
    EXPECT_TRUE(g.is_symmetric());
    // Brute force: the k nearest of every point must be among its neighbours.
    const int n = options.num_points;
    for (int q = 0; q < n; ++q) {
      std::vector<std::pair<double, NodeId>> all;
      for (int i = 0; i < n; ++i) {
        if (i == q) continue;
        double d2 = 0.0;
        for (int a = 0; a < dimension; ++a) {
          const double diff = points[static_cast<std::size_t>(i) * dimension + a] -
                              points[static_cast<std::size_t>(q) * dimension + a];
          d2 += diff * diff;
        }
        all.push_back({d2, static_cast<NodeId>(i)});
      }
      std::sort(all.begin(), all.end());
      const auto heads = g.Neighbors(static_cast<NodeId>(q));
      ASSERT_GE(heads.size(), 5u);
      for (int j = 0; j < 5; ++j) {
        const auto it = std::find(heads.begin(), heads.end(), all[j].second);
        ASSERT_NE(it, heads.end()) << "point " << q << " neighbour " << j << " d=" << dimension;
        EXPECT_DOUBLE_EQ(g.Weights(static_cast<NodeId>(q))[it - heads.begin()],
                         std::sqrt(all[j].first));
      }
    }
  }
  KnnGraphOptions bad;
  bad.num_points = 10;
  bad.k = 10;
  EXPECT_THROW(GenerateKnnGraph(bad), InvalidArgument);
}

}  // namespace
}  // namespace ggk
