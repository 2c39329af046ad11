// Sample-graph diagnostics and the robust constructions (issue 34): edge counts against a brute
// force count, short-cut scores against Floyd-Warshall, a planted short-cut found and pruned,
// and every construction a subgraph or a reweighting of the naive graph.

#include "ggk/graph/edge_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <map>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_world.h"
#include "ggk/domains/noisy_domain.h"
#include "ggk/graph/graph_method.h"
#include "ggk/graph/sample_graph.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An 8 x 6 open room split by a wall with one door, under teleport noise (so that any
// transition is one the domain can produce).
NoisyDomain Room(double teleport) {
  return NoisyDomain(std::make_unique<GridWorld>(GridWorld::FromString("....#...\n"
                                                                       "....#...\n"
                                                                       "........\n"
                                                                       "....#...\n"
                                                                       "....#...\n"
                                                                       "....#..G\n",
                                                                       "room")),
                     {0.0, teleport});
}

SampleSet Walks(const Domain& domain, int walks, int length, std::uint64_t seed) {
  RandomWalkSampler::Options protocol;
  protocol.num_walks = walks;
  protocol.walk_length = length;
  Rng rng(seed);
  return RandomWalkSampler(protocol).Sample(domain, rng);
}

// All-pairs distances of a weighted undirected graph given as edges, without edge `skip`.
Eigen::MatrixXd FloydWarshall(int n, const std::vector<EdgeSupport>& edges, std::size_t skip) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n, n, kInf);
  for (int i = 0; i < n; ++i) d(i, i) = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (i == skip) continue;
    const EdgeSupport& e = edges[i];
    d(e.u, e.v) = d(e.v, e.u) = std::min(d(e.u, e.v), e.weight);
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d(i, j) = std::min(d(i, j), d(i, k) + d(k, j));
  return d;
}

Graph NaiveGraph(const Domain& domain, const std::vector<EdgeSupport>& edges) {
  std::vector<Arc> arcs;
  for (const EdgeSupport& e : edges) arcs.push_back({e.u, e.v, e.weight});
  return Graph::Undirected(domain.num_states(), std::move(arcs));
}

TEST(SampleEdges, CountsSharesAndWeightsMatchABruteForceCount) {
  const NoisyDomain room = Room(0.02);
  const SampleSet samples = Walks(room, 6, 150, 5);
  std::map<std::pair<StateId, StateId>, int> directed;
  std::map<StateId, int> out;
  for (const Sample& x : samples) {
    ++out[x.s];
    if (x.s != x.s_next) ++directed[{x.s, x.s_next}];
  }
  const std::vector<EdgeSupport> edges = SampleEdges(samples, room, true);
  std::size_t undirected = 0;
  for (const auto& [pair, count] : directed)
    undirected += pair.first < pair.second || !directed.contains({pair.second, pair.first});
  ASSERT_EQ(edges.size(), undirected);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const EdgeSupport& e = edges[i];
    ASSERT_LT(e.u, e.v);
    if (i > 0) {
      EXPECT_TRUE(std::pair(edges[i - 1].u, edges[i - 1].v) < std::pair(e.u, e.v));
    }
    const int uv = directed.contains({e.u, e.v}) ? directed.at({e.u, e.v}) : 0;
    const int vu = directed.contains({e.v, e.u}) ? directed.at({e.v, e.u}) : 0;
    EXPECT_EQ(e.count_uv, uv);
    EXPECT_EQ(e.count_vu, vu);
    EXPECT_DOUBLE_EQ(e.share, std::max(uv > 0 ? static_cast<double>(uv) / out[e.u] : 0.0,
                                       vu > 0 ? static_cast<double>(vu) / out[e.v] : 0.0));
    EXPECT_GT(e.share, 0.0);
    EXPECT_DOUBLE_EQ(e.weight, (room.Coordinates(e.u) - room.Coordinates(e.v)).norm());
  }
}

TEST(ScoreShortcuts, EqualsFloydWarshallWithoutTheEdgeOverItsWeight) {
  const NoisyDomain room = Room(0.03);
  const SampleSet samples = Walks(room, 4, 120, 9);
  const std::vector<EdgeSupport> edges = SampleEdges(samples, room, true);
  constexpr double kHorizon = 6.0;
  // The naive graph without each edge, and the graph of the edges of at least 3 transitions.
  std::vector<EdgeSupport> supported;
  for (const EdgeSupport& e : edges) {
    if (e.count() >= 3) supported.push_back(e);
  }
  const std::vector<double> naive = ShortcutScores(NaiveGraph(room, edges), edges, kHorizon);
  const std::vector<double> trusted =
      ShortcutScores(EdgeGraph(room.num_states(), edges, 3), edges, kHorizon, 3);
  ASSERT_EQ(naive.size(), edges.size());
  const Eigen::MatrixXd through_supported =
      FloydWarshall(room.num_states(), supported, supported.size());
  int scored = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const EdgeSupport& e = edges[i];
    const auto expect = [&](double score, double d) {
      if (d <= kHorizon * e.weight) {
        EXPECT_NEAR(score, d / e.weight, 1e-12) << e.u << " - " << e.v;
      } else {
        EXPECT_EQ(score, kInf) << e.u << " - " << e.v;
      }
    };
    expect(naive[i], FloydWarshall(room.num_states(), edges, i)(e.u, e.v));
    if (e.count() >= 3) {
      EXPECT_TRUE(std::isnan(trusted[i]));
    } else {
      expect(trusted[i], through_supported(e.u, e.v));
      ++scored;
    }
  }
  EXPECT_GT(scored, 0);
}

TEST(ScoreShortcuts, FindsAPlantedShortCutAcrossTheWallAndPruneRemovesItAlone) {
  const NoisyDomain room = Room(0.01);
  // Every move of every state twice, and one planted transition across the wall.
  SampleSet samples;
  Rng unused(0);
  const auto& maze = dynamic_cast<const GridWorld&>(room.base());
  for (int round = 0; round < 2; ++round) {
    for (StateId s = 0; s < room.num_states(); ++s) {
      for (ActionId a : room.AllowedActions(s)) {
        const Transition t = room.base().Step(s, a, unused);
        samples.push_back({s, a, t.reward, t.next, t.absorbing});
      }
    }
  }
  const StateId left = maze.StateAt(4, 1);
  const StateId right = maze.StateAt(6, 1);
  samples.push_back({left, GridWorld::kUp, 0.0, right, false});
  const std::vector<EdgeSupport> edges = SampleEdges(samples, room, false);
  const std::vector<double> scores = ShortcutScores(NaiveGraph(room, edges), edges, 1000.0);
  // In a room every move has its way around a square (score 3); the two door edges are bridges
  // whose only other way is through the short-cut (score 8, like the short-cut's own).
  int above_three = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const EdgeSupport& e = edges[i];
    if (e.u == static_cast<NodeId>(std::min(left, right)) &&
        e.v == static_cast<NodeId>(std::max(left, right))) {
      EXPECT_EQ(e.count(), 1);
      EXPECT_EQ(scores[i], 8.0);  // up 3 to the door row, across 2, down 3
    } else {
      EXPECT_GE(e.count(), 2);
      if (scores[i] == 8.0) {
        ++above_three;
      } else {
        EXPECT_EQ(scores[i], 3.0) << e.u << " - " << e.v;
      }
    }
  }
  EXPECT_EQ(above_three, 2);
  SampleGraphOptions options;
  const Graph naive = BuildSampleGraph(samples, room, options);
  options.method = GraphMethod::Parse("prune:4:2");
  const Graph pruned = BuildSampleGraph(samples, room, options);
  EXPECT_EQ(pruned.num_arcs() + 2, naive.num_arcs());
  const auto heads = pruned.Neighbors(left);
  EXPECT_EQ(std::find(heads.begin(), heads.end(), static_cast<NodeId>(right)), heads.end());
}

// Every arc of `sub` is an arc of `naive` with the same weight (or, `reweighted`, any positive
// weight with the same arc set).
void ExpectSubgraph(const Graph& sub, const Graph& naive, bool reweighted) {
  std::map<std::pair<NodeId, NodeId>, double> arcs;
  for (const Arc& a : naive.arcs()) arcs[{a.tail, a.head}] = a.weight;
  for (const Arc& a : sub.arcs()) {
    ASSERT_TRUE(arcs.contains({a.tail, a.head})) << a.tail << " -> " << a.head;
    if (reweighted) {
      EXPECT_GT(a.weight, 0.0);
    } else {
      EXPECT_EQ(a.weight, (arcs[{a.tail, a.head}]));
    }
  }
  if (reweighted) {
    EXPECT_EQ(sub.num_arcs(), naive.num_arcs());
  }
}

TEST(GraphMethod, EveryConstructionIsASubgraphOrAReweightingOfTheNaiveGraph) {
  const NoisyDomain room = Room(0.02);
  const SampleSet samples = Walks(room, 5, 200, 21);
  const std::vector<EdgeSupport> edges = SampleEdges(samples, room, false);
  for (bool directed : {false, true}) {
    SampleGraphOptions options;
    options.directed = directed;
    const Graph naive = BuildSampleGraph(samples, room, options);
    for (const char* text : {"min-count:2", "min-count:4", "min-share:0.1", "prune", "prune:3:5",
                             "neg-log-p", "inverse-count"}) {
      options.method = GraphMethod::Parse(text);
      const Graph g = BuildSampleGraph(samples, room, options);
      ExpectSubgraph(g, naive,
                     options.method.kind == GraphMethod::Kind::kNegLogP ||
                         options.method.kind == GraphMethod::Kind::kInverseCount);
      if (options.method.kind == GraphMethod::Kind::kMinCount) {
        // Exactly the edges with at least K transitions.
        std::size_t expected = 0;
        for (const EdgeSupport& e : edges) {
          if (e.count() < options.method.min_count) continue;
          expected += directed ? (e.count_uv > 0) + (e.count_vu > 0) : 2;
        }
        EXPECT_EQ(g.num_arcs(), expected) << text;
      }
    }
  }
}

TEST(GraphMethod, PruneKeepsExactlyTheRareEdgesWhoseEndsAreCloseThroughSupportedOnes) {
  // Teleport 0.05: enough rare edges that they would vouch for each other in the naive graph.
  const NoisyDomain room = Room(0.05);
  const SampleSet samples = Walks(room, 5, 200, 8);
  const std::vector<EdgeSupport> edges = SampleEdges(samples, room, false);
  for (const auto& [r, k] : {std::pair{4.0, 3}, std::pair{2.5, 2}, std::pair{6.0, 5}}) {
    std::vector<EdgeSupport> supported;
    for (const EdgeSupport& e : edges) {
      if (e.count() >= k) supported.push_back(e);
    }
    const Eigen::MatrixXd d = FloydWarshall(room.num_states(), supported, supported.size());
    std::size_t expected = 0;
    int removed = 0;
    for (const EdgeSupport& e : edges) {
      const bool keep = e.count() >= k || d(e.u, e.v) <= r * e.weight;
      expected += keep ? 2 : 0;
      removed += keep ? 0 : 1;
    }
    SampleGraphOptions options;
    options.method = GraphMethod::Parse(fmt::format("prune:{}:{}", r, k));
    EXPECT_EQ(BuildSampleGraph(samples, room, options).num_arcs(), expected) << r << " " << k;
    EXPECT_GT(removed, 0);
  }
}

TEST(GraphMethod, NegLogPMakesRareTransitionsLongAndTheMedianMoveOne) {
  const NoisyDomain room = Room(0.02);
  const SampleSet samples = Walks(room, 5, 200, 4);
  std::vector<EdgeSupport> edges = SampleEdges(samples, room, false);
  SampleGraphOptions options;
  options.method = GraphMethod::Parse("neg-log-p");
  const Graph g = BuildSampleGraph(samples, room, options);
  std::vector<double> cost;
  for (const EdgeSupport& e : edges) cost.push_back(-std::log(e.share));
  std::vector<double> sorted = cost;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto heads = g.Neighbors(edges[i].u);
    const auto at = std::find(heads.begin(), heads.end(), edges[i].v) - heads.begin();
    EXPECT_NEAR(g.Weights(edges[i].u)[at], std::max(cost[i] / median, 0.01), 1e-12);
  }
}

TEST(GraphMethod, InverseCountWeighsEachEdgeByTheMedianCountOverItsOwn) {
  const NoisyDomain room = Room(0.02);
  const SampleSet samples = Walks(room, 5, 200, 6);
  const std::vector<EdgeSupport> edges = SampleEdges(samples, room, true);
  SampleGraphOptions options;
  options.weights = EdgeWeights::kEuclidean;
  options.method = GraphMethod::Parse("inverse-count");
  const Graph g = BuildSampleGraph(samples, room, options);
  std::vector<int> counts;
  for (const EdgeSupport& e : edges) counts.push_back(e.count());
  std::sort(counts.begin(), counts.end());
  const double median = counts[counts.size() / 2];
  for (const EdgeSupport& e : edges) {
    const auto heads = g.Neighbors(e.u);
    const auto at = std::find(heads.begin(), heads.end(), e.v) - heads.begin();
    EXPECT_NEAR(g.Weights(e.u)[at], e.weight * median / e.count(), 1e-12);
  }
}

TEST(GraphMethod, ParsesItsFormsAndRefusesOthersByName) {
  for (const char* text : {"naive", "min-count:3", "min-share:0.25", "neg-log-p", "inverse-count",
                           "prune:4:3", "split"})
    EXPECT_EQ(GraphMethod::Parse(text).ToString(), text);
  EXPECT_EQ(GraphMethod::Parse("prune").ToString(), "prune:3:3");
  EXPECT_EQ(GraphMethod::Parse("min-count").min_count, 2);
  for (const char* text :
       {"", "naive:1", "min-count:0", "min-count:1.5", "min-share:0", "min-share:2", "prune:1",
        "prune:4:0", "prune:4:3:2", "prune:x", "neg-log-p:2", "pruned"}) {
    EXPECT_THROW(GraphMethod::Parse(text), InvalidArgument) << text;
  }
}

}  // namespace
}  // namespace ggk
