#include "ggk/graph/shortest_path_engine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/bounded_search.h"
#include "testing/graph_oracles.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<const ShortestPathEngine> Engine(ShortestPathAlgorithm algorithm,
                                                 const Graph& graph, int threads = 1) {
  ShortestPathEngine::Options options;
  options.algorithm = algorithm;
  options.num_threads = threads;
  options.landmarks.num_landmarks = 4;
  auto engine = ShortestPathEngine::Create(graph, options);
  return engine;
}

class EveryEngine : public ::testing::TestWithParam<ShortestPathAlgorithm> {};

// 500 seeded random graphs: 1 to 60 nodes, sparse to dense, zero weights, duplicate arcs,
// self-loops, disconnected parts, directed and undirected. BFS gets unit weights.
TEST_P(EveryEngine, EqualsFloydWarshallOnRandomGraphs) {
  const ShortestPathAlgorithm algorithm = GetParam();
  Rng rng(2024);
  for (int trial = 0; trial < 500; ++trial) {
    testing::RandomGraphSpec spec;
    spec.num_nodes = 1 + static_cast<NodeId>(rng.UniformInt(60));
    spec.num_arcs = rng.UniformInt(4 * spec.num_nodes + 1);
    spec.directed = rng.UniformInt(2) == 0;
    spec.max_weight = static_cast<int>(rng.UniformInt(30));
    spec.unit =
        algorithm == ShortestPathAlgorithm::kBfs || algorithm == ShortestPathAlgorithm::kMultiBfs;
    const std::vector<Arc> arcs = testing::RandomArcs(spec, rng);
    const Graph graph = spec.directed ? Graph::Directed(spec.num_nodes, arcs)
                                      : Graph::Undirected(spec.num_nodes, arcs);
    const std::vector<double> oracle = testing::FloydWarshall(spec.num_nodes, arcs, spec.directed);
    const auto engine = Engine(algorithm, graph);
    const auto query = engine->CreateQuery();
    std::vector<double> dist(spec.num_nodes);
    const NodeId n = spec.num_nodes;
    for (NodeId s = 0; s < n; ++s) {
      query->OneToAll(s, dist);
      for (NodeId t = 0; t < n; ++t) {
        ASSERT_EQ(dist[t], oracle[static_cast<std::size_t>(s) * n + t])
            << "trial " << trial << " " << s << "->" << t;
      }
    }
    // Point-to-point on a few pairs, sharing the query object (workspace reuse).
    for (int k = 0; k < 10; ++k) {
      const auto s = static_cast<NodeId>(rng.UniformInt(n));
      const auto t = static_cast<NodeId>(rng.UniformInt(n));
      ASSERT_EQ(query->PointToPoint(s, t), oracle[static_cast<std::size_t>(s) * n + t])
          << "trial " << trial << " pair " << s << "->" << t;
    }
  }
}

TEST_P(EveryEngine, ManyToAllDoesNotDependOnTheThreadCount) {
  RandomGridGraphOptions options;
  options.maze.width = 40;
  options.maze.height = 40;
  options.weights =
      GetParam() == ShortestPathAlgorithm::kBfs || GetParam() == ShortestPathAlgorithm::kMultiBfs
          ? GridWeights::kUnit
          : GridWeights::kRandomInteger;
  const Graph graph = GenerateRandomGridGraph(options);
  std::vector<NodeId> sources;
  for (NodeId k = 0; k < 9; ++k) sources.push_back(k * graph.num_nodes() / 9);
  QueryStats one_stats;
  QueryStats three_stats;
  const DistanceTable one = Engine(GetParam(), graph, 1)->ManyToAll(sources, &one_stats);
  const DistanceTable three = Engine(GetParam(), graph, 3)->ManyToAll(sources, &three_stats);
  EXPECT_EQ(one, three);
  EXPECT_EQ(one_stats.settled, three_stats.settled);
  EXPECT_EQ(one_stats.queries, 9u);
  // The binary-heap engine is the reference for every other engine: bit-identical rows.
  EXPECT_EQ(one, Engine(ShortestPathAlgorithm::kBinaryHeap, graph)->ManyToAll(sources));
}

TEST_P(EveryEngine, UnreachableNodesAreInfiniteAndStatsCountTheWork) {
  const Graph graph = Graph::Directed(4, {{0, 1, 1.0}, {1, 2, 1.0}});
  const auto engine = Engine(GetParam(), graph);
  const auto query = engine->CreateQuery();
  std::vector<double> dist(4);
  query->OneToAll(0, dist);
  EXPECT_EQ(dist, (std::vector<double>{0.0, 1.0, 2.0, kUnreachable}));
  EXPECT_EQ(query->PointToPoint(2, 0), kUnreachable);
  EXPECT_EQ(query->PointToPoint(0, 3), kUnreachable);
  EXPECT_EQ(query->stats().queries, 3u);
  EXPECT_GE(query->stats().settled, 3u);
  EXPECT_GE(query->stats().relaxed, 2u);
  EXPECT_GE(query->stats().pushes, 3u);
}

INSTANTIATE_TEST_SUITE_P(
    Engines, EveryEngine,
    ::testing::Values(ShortestPathAlgorithm::kNaive, ShortestPathAlgorithm::kBinaryHeap,
                      ShortestPathAlgorithm::kBinaryHeapLazy, ShortestPathAlgorithm::kFibonacciHeap,
                      ShortestPathAlgorithm::kAlt, ShortestPathAlgorithm::kBfs,
                      ShortestPathAlgorithm::kRadix, ShortestPathAlgorithm::kBidirectional,
                      ShortestPathAlgorithm::kBidirectionalAlt, ShortestPathAlgorithm::kMultiBfs),
    [](const auto& param_info) {
      std::string name = ToString(param_info.param);
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

TEST(BfsEngine, EqualsDijkstraOnUnitGraphs) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    RandomGridGraphOptions options;
    options.maze.width = 60;
    options.maze.height = 50;
    options.maze.seed = seed;
    const Graph graph = GenerateRandomGridGraph(options);
    const std::vector<NodeId> sources = {0, graph.num_nodes() / 2, graph.num_nodes() - 1};
    EXPECT_EQ(Engine(ShortestPathAlgorithm::kBfs, graph)->ManyToAll(sources),
              Engine(ShortestPathAlgorithm::kBinaryHeap, graph)->ManyToAll(sources));
  }
}

TEST(BfsEngine, RefusesWeightedGraphsNamingTheArc) {
  const Graph graph = Graph::Directed(3, {{0, 1, 1.0}, {1, 2, 2.5}});
  const ShortestPathEngine::Options bfs{ShortestPathAlgorithm::kBfs, {}, 1};
  try {
    ShortestPathEngine::Create(graph, bfs);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("arc 1 -> 2 has weight 2.5"));
    EXPECT_THAT(e.what(), HasSubstr("binary"));
  }
  const Graph zero = Graph::Directed(2, {{0, 1, 0.0}});
  EXPECT_THROW(ShortestPathEngine::Create(zero, bfs), InvalidArgument);
}

// Every query checks its nodes once: out of range is an error, not a wild read.
TEST(MultiBfsEngine, BatchesOf64EqualSingleBreadthFirstSearches) {
  // 150 sources (three batches, the last partial), duplicates within a batch, on a random
  // unit-weight graph with unreachable parts: every row equals the BFS engine's, and the work
  // counts one settled node per (source, reached node).
  Rng rng(9);
  testing::RandomGraphSpec spec;
  spec.num_nodes = 400;
  spec.num_arcs = 700;
  spec.unit = true;
  const Graph graph = Graph::Directed(spec.num_nodes, testing::RandomArcs(spec, rng));
  std::vector<NodeId> sources;
  for (int i = 0; i < 150; ++i) sources.push_back(static_cast<NodeId>(rng.UniformInt(400)));
  sources[5] = sources[6];
  QueryStats multi_stats;
  const DistanceTable multi =
      Engine(ShortestPathAlgorithm::kMultiBfs, graph, 2)->ManyToAll(sources, &multi_stats);
  EXPECT_EQ(multi, Engine(ShortestPathAlgorithm::kBfs, graph)->ManyToAll(sources));
  std::uint64_t reached = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    for (double d : multi.Row(i)) reached += std::isfinite(d) ? 1 : 0;
  }
  EXPECT_EQ(multi_stats.settled, reached);
  EXPECT_EQ(multi_stats.queries, 150u);
  EXPECT_TRUE(Engine(ShortestPathAlgorithm::kMultiBfs, graph)->batches_sources());
  const Graph weighted = Graph::Directed(2, {{0, 1, 2.0}});
  EXPECT_THAT([&] { Engine(ShortestPathAlgorithm::kMultiBfs, weighted); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("engine multi-bfs needs unit weights, but arc 0 -> 1")));
}

// Levels are buffered in 16 bits from a base that moves when the diameter outgrows them: on a
// directed path of 140,000 nodes (levels up to 139,999, two moves of the base) every distance
// equals its closed form j - i, and nodes before a source stay unreachable.
TEST(MultiBfsEngine, DistancesBeyondTheLevelBufferEqualTheClosedForm) {
  constexpr NodeId n = 140000;
  std::vector<Arc> arcs;
  for (NodeId v = 0; v + 1 < n; ++v) arcs.push_back({v, v + 1, 1.0});
  const Graph path = Graph::Directed(n, std::move(arcs));
  const std::vector<NodeId> sources = {0, 1, 65534, 65535, 70000, n - 1};
  const DistanceTable table = Engine(ShortestPathAlgorithm::kMultiBfs, path)->ManyToAll(sources);
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const auto row = table.Row(i);
    std::int64_t wrong = 0;
    for (NodeId v = 0; v < n; ++v) {
      const double expected =
          v < sources[i] ? std::numeric_limits<double>::infinity() : double(v - sources[i]);
      wrong += row[v] == expected ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0) << "source " << sources[i];
  }
}

TEST(RadixEngine, RefusesWeightsItCannotKeepExact) {
  ShortestPathEngine::Options radix;
  radix.algorithm = ShortestPathAlgorithm::kRadix;
  const Graph fractional = Graph::Directed(3, {{0, 1, 1.0}, {1, 2, 2.5}});
  EXPECT_THAT(
      [&] { ShortestPathEngine::Create(fractional, radix); },
      ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("arc 1 -> 2 has weight 2.5")));
  const Graph huge = Graph::Directed(3, {{0, 1, 4294967296.0}});
  EXPECT_THAT([&] { ShortestPathEngine::Create(huge, radix); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("below 2^32")));
  // Path lengths past 2^53 would stop being exact: refused by the bound (n - 1) * largest.
  std::vector<Arc> chain;
  for (NodeId v = 0; v + 1 < 3000000; v += 1000) chain.push_back({v, v + 1, 4e9});
  const Graph long_paths = Graph::Directed(3000000, chain);
  EXPECT_THAT([&] { ShortestPathEngine::Create(long_paths, radix); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("2^53")));
}

TEST(ShortestPathQuery, ChecksItsNodesOnce) {
  const Graph graph = Graph::Directed(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  for (auto algorithm :
       {ShortestPathAlgorithm::kNaive, ShortestPathAlgorithm::kBinaryHeap,
        ShortestPathAlgorithm::kBinaryHeapLazy, ShortestPathAlgorithm::kFibonacciHeap,
        ShortestPathAlgorithm::kAlt, ShortestPathAlgorithm::kBfs}) {
    ShortestPathEngine::Options options;
    options.algorithm = algorithm;
    options.landmarks.num_landmarks = 1;
    const auto engine = ShortestPathEngine::Create(graph, options);
    const auto query = engine->CreateQuery();
    std::vector<double> d(3);
    EXPECT_THROW(query->OneToAll(3, d), InvalidArgument) << ToString(algorithm);
    std::vector<double> short_output(2);
    EXPECT_THROW(query->OneToAll(0, short_output), InvalidArgument) << ToString(algorithm);
    EXPECT_THROW(query->PointToPoint(0, 3), InvalidArgument) << ToString(algorithm);
    EXPECT_THROW(query->PointToPoint(7, 0), InvalidArgument) << ToString(algorithm);
    EXPECT_EQ(query->PointToPoint(0, 2), 2.0) << ToString(algorithm);
    query->OneToAll(1, d);
    EXPECT_EQ(d[2], 1.0) << ToString(algorithm);
    EXPECT_EQ(engine->graph().num_nodes(), 3u);
  }
}

TEST(ShortestPathEngine, RejectsInvalidOptionsAndSources) {
  const Graph graph = Graph::Directed(2, {{0, 1, 1.0}});
  ShortestPathEngine::Options options;
  options.num_threads = -1;
  EXPECT_THROW(ShortestPathEngine::Create(graph, options), InvalidArgument);
  options.num_threads = 1;
  options.algorithm = ShortestPathAlgorithm::kAlt;
  options.landmarks.num_landmarks = 0;
  EXPECT_THROW(ShortestPathEngine::Create(graph, options), InvalidArgument);
  EXPECT_THROW(ShortestPathAlgorithmFromString("dial"), InvalidArgument);
  EXPECT_EQ(ShortestPathAlgorithmFromString("fibonacci"), ShortestPathAlgorithm::kFibonacciHeap);
  const auto engine = Engine(ShortestPathAlgorithm::kBinaryHeap, graph);
  const std::vector<NodeId> bad = {0, 5};
  try {
    engine->ManyToAll(bad);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("source 5 (position 1) is outside [0, 2)"));
  }
}

// BoundedSearch returns exactly the nodes within the radius, each once, with Floyd-Warshall's
// distance, in non-decreasing order; one object serves every query (workspace reset).
TEST(BoundedSearch, ReturnsExactlyTheNodesWithinTheRadius) {
  Rng rng(77);
  for (int trial = 0; trial < 300; ++trial) {
    testing::RandomGraphSpec spec;
    spec.num_nodes = 1 + static_cast<NodeId>(rng.UniformInt(50));
    spec.num_arcs = rng.UniformInt(4 * spec.num_nodes + 1);
    spec.directed = rng.UniformInt(2) == 0;
    spec.max_weight = static_cast<int>(rng.UniformInt(20));
    const std::vector<Arc> arcs = testing::RandomArcs(spec, rng);
    const Graph graph = spec.directed ? Graph::Directed(spec.num_nodes, arcs)
                                      : Graph::Undirected(spec.num_nodes, arcs);
    const NodeId n = spec.num_nodes;
    const std::vector<double> oracle = testing::FloydWarshall(n, arcs, spec.directed);
    BoundedSearch search(graph);
    for (NodeId s = 0; s < n; ++s) {
      const double radius = rng.UniformInt(4) == 0 ? std::numeric_limits<double>::infinity()
                                                   : static_cast<double>(rng.UniformInt(40));
      const auto reached = search.Run(s, radius);
      std::vector<int> seen(n, 0);
      double previous = 0.0;
      for (const auto& [v, d] : reached) {
        ASSERT_LT(v, n);
        ++seen[v];
        ASSERT_EQ(d, oracle[static_cast<std::size_t>(s) * n + v]) << "trial " << trial;
        ASSERT_GE(d, previous);
        previous = d;
      }
      for (NodeId v = 0; v < n; ++v) {
        const double d = oracle[static_cast<std::size_t>(s) * n + v];
        const int expected = std::isfinite(d) && d <= radius ? 1 : 0;
        ASSERT_EQ(seen[v], expected) << "trial " << trial << " " << s << "->" << v;
      }
    }
  }
}

TEST(BoundedSearch, SettlesOnlyTheNeighbourhoodAndRefusesBadArguments) {
  std::vector<Arc> edges;
  for (NodeId y = 0; y < 100; ++y) {
    for (NodeId x = 0; x < 100; ++x) {
      if (x + 1 < 100) edges.push_back({y * 100 + x, y * 100 + x + 1, 1.0});
      if (y + 1 < 100) edges.push_back({y * 100 + x, (y + 1) * 100 + x, 1.0});
    }
  }
  const Graph grid = Graph::Undirected(10000, edges);
  BoundedSearch search(grid);
  const auto reached = search.Run(5050, 3.0);
  EXPECT_EQ(reached.size(), 25U);  // the L1 ball of radius 3 on a grid: 2 r^2 + 2 r + 1
  EXPECT_EQ(search.stats().settled, 25U);
  EXPECT_THROW(search.Run(10000, 1.0), InvalidArgument);
  EXPECT_THROW(search.Run(0, -1.0), InvalidArgument);
  EXPECT_THROW(search.Run(0, std::nan("")), InvalidArgument);
}

}  // namespace
}  // namespace ggk
