#include "ggk/graph/landmark_index.h"

#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/shortest_path_engine.h"
#include "testing/graph_oracles.h"

namespace ggk {
namespace {

class EveryStrategy : public ::testing::TestWithParam<LandmarkStrategy> {};

std::unique_ptr<const ShortestPathEngine> Engine(ShortestPathAlgorithm algorithm,
                                                 const Graph& graph, LandmarkStrategy strategy) {
  ShortestPathEngine::Options options;
  options.algorithm = algorithm;
  options.landmarks.strategy = strategy;
  options.landmarks.num_landmarks = 16;
  auto engine = ShortestPathEngine::Create(graph, options);
  return engine;
}

// Grids of at least 1e4 nodes, unit and integer weights: ALT point-to-point equals Dijkstra on
// thousands of random pairs, and settles fewer nodes.
TEST_P(EveryStrategy, PointToPointEqualsDijkstraOnLargeGrids) {
  for (GridWeights weights : {GridWeights::kUnit, GridWeights::kRandomInteger}) {
    RandomGridGraphOptions options;
    options.maze.width = 130;
    options.maze.height = 110;
    options.maze.wall_probability = 0.2;
    options.weights = weights;
    const Graph graph = GenerateRandomGridGraph(options);
    ASSERT_GE(graph.num_nodes(), 10000u);
    const auto alt = Engine(ShortestPathAlgorithm::kAlt, graph, GetParam());
    const auto dijkstra = Engine(ShortestPathAlgorithm::kBinaryHeap, graph, GetParam());
    ASSERT_EQ(alt->landmark_index()->num_landmarks(), 16u);
    const auto alt_query = alt->CreateQuery();
    const auto dijkstra_query = dijkstra->CreateQuery();
    Rng rng(77);
    for (int k = 0; k < 2000; ++k) {
      const auto s = static_cast<NodeId>(rng.UniformInt(graph.num_nodes()));
      const auto t = static_cast<NodeId>(rng.UniformInt(graph.num_nodes()));
      ASSERT_EQ(alt_query->PointToPoint(s, t), dijkstra_query->PointToPoint(s, t))
          << s << " -> " << t;
    }
    EXPECT_LT(alt_query->stats().settled * 3, dijkstra_query->stats().settled)
        << "ALT should settle far fewer nodes than Dijkstra";
  }
}

TEST_P(EveryStrategy, PotentialIsFeasibleOnEveryArc) {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const bool directed = trial % 2 == 0;
    const Graph graph = testing::RandomGraph({300, 1200, directed, 50, false}, rng);
    LandmarkIndex::Options options;
    options.strategy = GetParam();
    options.num_landmarks = 8;
    options.seed = trial;
    const LandmarkIndex index = LandmarkIndex::Build(graph, options);
    // Landmarks are distinct.
    std::vector<NodeId> landmarks = index.landmarks();
    std::sort(landmarks.begin(), landmarks.end());
    EXPECT_EQ(std::adjacent_find(landmarks.begin(), landmarks.end()), landmarks.end());
    const std::vector<double> exact = testing::FloydWarshall(graph.num_nodes(), graph.arcs(), true);
    for (int k = 0; k < 10; ++k) {
      const auto t = static_cast<NodeId>(rng.UniformInt(graph.num_nodes()));
      for (const Arc& arc : graph.arcs()) {
        const double pu = index.LowerBound(arc.tail, t);
        const double pv = index.LowerBound(arc.head, t);
        if (pu == kUnreachable) continue;  // u provably cannot reach t: no arc from u matters
        ASSERT_GE(arc.weight - pu + pv, 0.0) << "reduced cost of " << arc.tail << "->" << arc.head;
      }
      for (NodeId v = 0; v < graph.num_nodes(); ++v) {
        ASSERT_LE(index.LowerBound(v, t),
                  exact[static_cast<std::size_t>(v) * graph.num_nodes() + t]);
      }
      EXPECT_EQ(index.LowerBound(t, t), 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Strategies, EveryStrategy,
                         ::testing::Values(LandmarkStrategy::kRandom, LandmarkStrategy::kFarthest,
                                           LandmarkStrategy::kAvoid),
                         [](const auto& param_info) { return ToString(param_info.param); });

TEST(LandmarkIndex, FarthestPutsALandmarkInEveryComponent) {
  // Three components; with three landmarks, farthest selection covers each.
  const Graph graph =
      Graph::Undirected(9, {{0, 1, 1}, {1, 2, 1}, {3, 4, 1}, {4, 5, 1}, {6, 7, 1}, {7, 8, 1}});
  LandmarkIndex::Options options;
  options.strategy = LandmarkStrategy::kFarthest;
  options.num_landmarks = 3;
  const LandmarkIndex index = LandmarkIndex::Build(graph, options);
  std::vector<int> components;
  for (NodeId l : index.landmarks()) components.push_back(static_cast<int>(l / 3));
  std::sort(components.begin(), components.end());
  EXPECT_EQ(components, (std::vector<int>{0, 1, 2}));
}

TEST(LandmarkIndex, RejectsInvalidOptions) {
  LandmarkIndex::Options options;
  options.num_landmarks = 65;
  EXPECT_THROW(options.Validate(), InvalidArgument);
  EXPECT_THROW(LandmarkStrategyFromString("planar"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
