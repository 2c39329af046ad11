#include "ggk/graph/graph.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "testing/graph_oracles.h"

namespace ggk {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(Graph, StoresSortedCsrAndMergesDuplicatesToTheSmallestWeight) {
  const Graph g =
      Graph::Directed(4, {{0, 2, 5.0}, {0, 1, 3.0}, {0, 2, 1.5}, {2, 2, 7.0}, {3, 0, 0.0}});
  EXPECT_EQ(g.num_nodes(), 4u);
  EXPECT_EQ(g.num_arcs(), 3u);  // duplicate merged, self-loop dropped
  EXPECT_THAT(g.Neighbors(0), ElementsAre(1u, 2u));
  EXPECT_THAT(g.Weights(0), ElementsAre(3.0, 1.5));
  EXPECT_TRUE(g.Neighbors(2).empty());
  EXPECT_THAT(g.Weights(3), ElementsAre(0.0));  // zero weights are allowed
  EXPECT_FALSE(g.has_unit_weights());
  EXPECT_EQ(g.memory_bytes(), 5 * 4 + 3 * 4 + 3 * 8u);
}

TEST(Graph, UndirectedStoresBothArcs) {
  const Graph g = Graph::Undirected(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  EXPECT_EQ(g.num_arcs(), 4u);
  EXPECT_THAT(g.Neighbors(1), ElementsAre(0u, 2u));
  EXPECT_TRUE(g.has_unit_weights());
  EXPECT_TRUE(g.is_symmetric());
  EXPECT_FALSE(Graph::Directed(3, {{0, 1, 1.0}}).is_symmetric());
}

TEST(Graph, ReversedReversesEveryArc) {
  Rng rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const Graph g = testing::RandomGraph({20, 60, true, 9, false}, rng);
    const Graph r = g.Reversed();
    EXPECT_EQ(r.num_arcs(), g.num_arcs());
    for (const Arc& a : g.arcs()) {
      const auto heads = r.Neighbors(a.head);
      const auto it = std::find(heads.begin(), heads.end(), a.tail);
      ASSERT_NE(it, heads.end());
      EXPECT_EQ(r.Weights(a.head)[it - heads.begin()], a.weight);
    }
    EXPECT_EQ(r.Reversed(), g);
  }
}

TEST(Graph, RejectsNegativeWeightNamingTheArc) {
  try {
    Graph::Directed(3, {{0, 1, 1.0}, {1, 2, -2.5}}, "input.gr");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("input.gr: arc 1 (1 -> 2) has weight -2.5"));
  }
}

// Issue 31: two arcs of 1e308 in a row summed to inf, which the engines report as unreachable. A
// graph whose largest weight times (nodes - 1) leaves the double range is refused by name; up to
// that bound every path length, the chain's full length included, is finite.
TEST(Graph, RefusesWeightsWhosePathSumsCouldOverflow) {
  try {
    Graph::Directed(3, {{0, 1, 1e308}, {1, 2, 1e308}}, "huge.gr");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("huge.gr: weights up to 1e+308 over 3 nodes could overflow"));
  }
  EXPECT_THROW(Graph::Undirected(4, {{0, 1, 1.0}, {2, 3, 7e307}}), InvalidArgument);
  // A self-loop never lies on a shortest path: it is dropped before the bound is applied.
  EXPECT_NO_THROW(Graph::Directed(2, {{0, 0, 1e308}, {0, 1, 1.0}}));
  std::vector<Arc> chain;
  for (NodeId u = 0; u + 1 < 10; ++u) chain.push_back({u, u + 1, 1e307});
  const Graph g = Graph::Directed(10, chain);
  double length = 0.0;
  for (NodeId u = 0; u + 1 < 10; ++u) length += g.Weights(u)[0];
  EXPECT_TRUE(std::isfinite(length));
  EXPECT_DOUBLE_EQ(length, 9e307);
}

TEST(Graph, RejectsNonFiniteWeightAndIdsOutOfRange) {
  EXPECT_THROW(Graph::Directed(2, {{0, 1, std::nan("")}}), InvalidArgument);
  EXPECT_THROW(Graph::Directed(2, {{0, 1, std::numeric_limits<double>::infinity()}}),
               InvalidArgument);
  try {
    Graph::Undirected(2, {{0, 2, 1.0}});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("arc 0 (0 -> 2) has a node id outside [0, 2)"));
  }
}

}  // namespace
}  // namespace ggk
