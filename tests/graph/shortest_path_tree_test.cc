#include "ggk/graph/shortest_path_tree.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/graph/shortest_path_engine.h"
#include "testing/graph_oracles.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

// The weight of the arc u -> v, or NaN when there is none.
double ArcWeight(const Graph& g, NodeId u, NodeId v) {
  const auto heads = g.Neighbors(u);
  for (std::size_t k = 0; k < heads.size(); ++k) {
    if (heads[k] == v) return g.Weights(u)[k];
  }
  return NAN;
}

TEST(ShortestPathTree, RoutesAreShortestAgainstFloydWarshall) {
  Rng rng(17);
  for (int round = 0; round < 20; ++round) {
    testing::RandomGraphSpec spec;
    spec.num_nodes = 12 + static_cast<NodeId>(round);
    spec.num_arcs = 3 * spec.num_nodes;
    spec.directed = round % 2 == 0;
    spec.max_weight = round % 3 == 0 ? 2 : 20;  // zero-weight arcs and ties
    const std::vector<Arc> arcs = testing::RandomArcs(spec, rng);
    const Graph g = spec.directed ? Graph::Directed(spec.num_nodes, arcs)
                                  : Graph::Undirected(spec.num_nodes, arcs);
    const std::vector<double> oracle = testing::FloydWarshall(spec.num_nodes, arcs, spec.directed);
    const auto engine = ShortestPathEngine::Create(g, {});
    const auto query = engine->CreateQuery();
    std::vector<double> d(spec.num_nodes);
    for (NodeId s = 0; s < spec.num_nodes; ++s) {
      query->OneToAll(s, d);
      const std::vector<NodeId> tree = TreeFromDistances(g, d, s);
      EXPECT_EQ(tree[s], kNoNode);
      for (NodeId t = 0; t < spec.num_nodes; ++t) {
        const double expected = oracle[static_cast<std::size_t>(s) * spec.num_nodes + t];
        const std::vector<NodeId> path = PathTo(tree, s, t);
        if (std::isinf(expected)) {
          EXPECT_TRUE(path.empty()) << s << " -> " << t;
          EXPECT_EQ(tree[t], kNoNode);
          continue;
        }
        ASSERT_FALSE(path.empty()) << s << " -> " << t;
        EXPECT_EQ(path.front(), s);
        EXPECT_EQ(path.back(), t);
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < path.size(); ++i) {
          const double w = ArcWeight(g, path[i], path[i + 1]);
          ASSERT_FALSE(std::isnan(w)) << "no arc " << path[i] << " -> " << path[i + 1];
          length += w;
        }
        EXPECT_EQ(length, expected) << s << " -> " << t;
        EXPECT_LE(path.size(), spec.num_nodes);
      }
    }
  }
}

TEST(ShortestPathTree, ZeroWeightCyclesStayATree) {
  // 0 -> 1 -> 2 -> 1 with weights 0: every node at distance 0.
  const Graph g = Graph::Directed(3, {{0, 1, 0.0}, {1, 2, 0.0}, {2, 1, 0.0}});
  const std::vector<double> d = {0.0, 0.0, 0.0};
  const std::vector<NodeId> tree = TreeFromDistances(g, d, 0);
  EXPECT_EQ(tree, (std::vector<NodeId>{kNoNode, 0, 1}));
  EXPECT_EQ(PathTo(tree, 0, 2), (std::vector<NodeId>{0, 1, 2}));
  EXPECT_EQ(PathTo(tree, 0, 0), (std::vector<NodeId>{0}));
}

TEST(ShortestPathTree, DistancesOfAnotherGraphAreRefused) {
  const Graph g = Graph::Directed(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  EXPECT_THAT(
      [&] {
        TreeFromDistances(g, std::vector<double>{0.0, 1.0, 5.0}, 0);
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("node 2 has distance 5")));
  EXPECT_THAT(
      [&] {
        TreeFromDistances(g, std::vector<double>{0.0, 1.0}, 0);
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("2 distances")));
  EXPECT_THAT(
      [&] {
        TreeFromDistances(g, std::vector<double>{1.0, 1.0, 2.0}, 0);
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("distance 0")));
  const std::vector<NodeId> cyclic = {1, 0, kNoNode};
  EXPECT_THAT([&] { PathTo(cyclic, 2, 0); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("cycle")));
}

}  // namespace
}  // namespace ggk
