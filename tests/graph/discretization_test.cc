#include "ggk/graph/discretization.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/graph/components.h"
#include "testing/graph_oracles.h"

namespace ggk {
namespace {

using PointMatrix = PointIndex::PointMatrix;

PointMatrix RandomPoints(int n, int d, std::uint64_t seed) {
  Rng rng(seed);
  PointMatrix x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = rng.UniformDouble();
  return x;
}

TEST(PointIndex, NearestAndKNearestMatchBruteForce) {
  const PointMatrix points = RandomPoints(500, 5, 1);
  const PointMatrix queries = RandomPoints(200, 5, 2);
  const PointIndex index(points);
  std::vector<std::pair<std::uint32_t, double>> found;
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    std::vector<std::pair<double, int>> all;
    for (Eigen::Index i = 0; i < points.rows(); ++i)
      all.emplace_back((points.row(i) - queries.row(q)).squaredNorm(), static_cast<int>(i));
    std::sort(all.begin(), all.end());
    const auto [nearest, distance] = index.Nearest(queries.row(q).data());
    EXPECT_EQ(nearest, all[0].second);
    EXPECT_NEAR(distance, std::sqrt(all[0].first), 1e-12);
    index.KNearest(queries.row(q).data(), 7, &found);
    ASSERT_EQ(found.size(), 7u);
    for (int j = 0; j < 7; ++j) EXPECT_EQ(static_cast<int>(found[j].first), all[j].second);
  }
  // NearestAll gives the same answers whatever the thread count.
  Eigen::VectorXd d1;
  Eigen::VectorXd d2;
  const PointMatrix many = RandomPoints(5000, 5, 3);
  EXPECT_EQ(index.NearestAll(many, &d1, 1), index.NearestAll(many, &d2, 2));
  EXPECT_EQ(d1, d2);
  EXPECT_THROW(PointIndex(PointMatrix(0, 3)), InvalidArgument);
}

TEST(Discretization, DefaultGridIsThePapersForTwentyThousandSamples) {
  EXPECT_EQ(DefaultSomGrid(20000, 1.2), (std::array<int, 2>{24, 29}));
  const auto [rows, columns] = DefaultSomGrid(2000, 1.2);
  EXPECT_NEAR(rows * columns, 5 * std::sqrt(2000.0), 0.1 * 5 * std::sqrt(2000.0));
}

// Units of a 1 x k map trained on a line must come out in order along it.
TEST(Discretization, SomOnALineIsOrderedWithTopographicErrorNearZero) {
  Rng rng(4);
  PointMatrix x(3000, 2);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double u = rng.UniformDouble();
    x(i, 0) = 10.0 * u;
    x(i, 1) = 5.0 * u + 0.01 * (rng.UniformDouble() - 0.5);
  }
  DiscretizationOptions options;
  options.rows = 1;
  options.columns = 20;
  const Discretization som = Discretize(x, options);
  ASSERT_EQ(som.units.rows(), 20);
  // Monotone along the line, in one direction or the other.
  const double first = som.units(1, 0) - som.units(0, 0);
  for (int j = 1; j < 20; ++j) EXPECT_GT((som.units(j, 0) - som.units(j - 1, 0)) * first, 0.0) << j;
  EXPECT_LT(som.topographic_error, 0.02);
  // The units cover the line: quantisation error about a quarter of the unit spacing.
  EXPECT_LT(som.quantization_error, 0.5 * std::hypot(10.0, 5.0) / 20);
}

TEST(Discretization, SomOnARingKeepsNeighboursAdjacent) {
  Rng rng(5);
  PointMatrix x(4000, 2);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double angle = 2 * std::numbers::pi * rng.UniformDouble();
    x(i, 0) = std::cos(angle);
    x(i, 1) = std::sin(angle);
  }
  DiscretizationOptions options;
  options.rows = 1;
  options.columns = 30;
  const Discretization som = Discretize(x, options);
  // A 1-D map on a ring: consecutive units are close in angle (at most a few unit spacings
  // apart, except once where the chain's two ends meet).
  int jumps = 0;
  for (int j = 1; j < 30; ++j) {
    const double a = std::atan2(som.units(j - 1, 1), som.units(j - 1, 0));
    const double b = std::atan2(som.units(j, 1), som.units(j, 0));
    double gap = std::abs(a - b);
    gap = std::min(gap, 2 * std::numbers::pi - gap);
    jumps += gap > 3 * 2 * std::numbers::pi / 30 ? 1 : 0;
  }
  EXPECT_LE(jumps, 1);
  EXPECT_LT(som.topographic_error, 0.05);
}

TEST(Discretization, DeterministicForAnyThreadCountAndWeightsEqualRepeats) {
  const PointMatrix x = RandomPoints(3000, 4, 6);
  DiscretizationOptions options;
  options.rows = 6;
  options.columns = 7;
  options.num_threads = 1;
  const Discretization one = Discretize(x, options);
  options.num_threads = 2;
  const Discretization two = Discretize(x, options);
  EXPECT_EQ(one.units, two.units);
  EXPECT_EQ(one.topographic_error, two.topographic_error);
  // Every point twice, or once with weight 2: the same map up to rounding.
  PointMatrix doubled(6000, 4);
  doubled << x, x;
  Eigen::VectorXd counts;
  std::vector<int> row_of;
  const PointMatrix distinct = DistinctRows(doubled, &counts, &row_of);
  ASSERT_EQ(distinct.rows(), 3000);
  EXPECT_EQ(counts, Eigen::VectorXd::Constant(3000, 2.0));
  for (int i = 0; i < 6000; ++i) EXPECT_EQ(distinct.row(row_of[i]), doubled.row(i));
  const Discretization weighted = Discretize(distinct, options, &counts);
  const Discretization repeated = Discretize(doubled, options);
  EXPECT_LT((weighted.units - repeated.units).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Discretization, KMeansFindsSeparatedClusters) {
  Rng rng(8);
  const double centers[3][2] = {{0, 0}, {10, 0}, {0, 10}};
  PointMatrix x(900, 2);
  for (int i = 0; i < 900; ++i) {
    x(i, 0) = centers[i % 3][0] + rng.UniformDouble() - 0.5;
    x(i, 1) = centers[i % 3][1] + rng.UniformDouble() - 0.5;
  }
  DiscretizationOptions options;
  options.method = DiscretizationMethod::kKMeans;
  options.clusters = 3;
  const Discretization km = Discretize(x, options);
  ASSERT_EQ(km.units.rows(), 3);
  for (const auto& c : centers) {
    double best = INFINITY;
    for (int j = 0; j < 3; ++j)
      best = std::min(best, std::hypot(km.units(j, 0) - c[0], km.units(j, 1) - c[1]));
    EXPECT_LT(best, 0.1);
  }
  EXPECT_TRUE(std::isnan(km.topographic_error));
  EXPECT_LT(km.quantization_error, 0.5);
}

TEST(Discretization, UnitGraphHasAnEdgeExactlyWhereATransitionCrossesUnits) {
  const PointMatrix units = RandomPoints(12, 3, 9);
  Rng rng(10);
  std::vector<int> from;
  std::vector<int> to;
  std::set<std::pair<int, int>> expected;
  for (int i = 0; i < 40; ++i) {
    from.push_back(static_cast<int>(rng.UniformInt(12)));
    to.push_back(static_cast<int>(rng.UniformInt(12)));
    if (from.back() != to.back())
      expected.insert({std::min(from.back(), to.back()), std::max(from.back(), to.back())});
  }
  const Graph g = BuildUnitGraph(units, from, to);
  EXPECT_TRUE(g.is_symmetric());
  std::set<std::pair<int, int>> edges;
  for (NodeId u = 0; u < g.num_nodes(); ++u) {
    const auto heads = g.Neighbors(u);
    const auto weights = g.Weights(u);
    for (std::size_t e = 0; e < heads.size(); ++e) {
      if (static_cast<int>(u) < static_cast<int>(heads[e]))
        edges.insert({u, static_cast<int>(heads[e])});
      EXPECT_DOUBLE_EQ(weights[e], (units.row(u) - units.row(heads[e])).norm());
    }
  }
  EXPECT_EQ(edges, expected);
}

TEST(Discretization, SpecStringsAndBadOptions) {
  EXPECT_EQ(ToString(DiscretizationFromString("som")), "som");
  const DiscretizationOptions grid = DiscretizationFromString("som:24x29");
  EXPECT_EQ(grid.rows, 24);
  EXPECT_EQ(grid.columns, 29);
  EXPECT_EQ(DiscretizationFromString("kmeans:50").clusters, 50);
  for (const char* bad :
       {"som:24", "som:0x3", "som:ax3", "kmeans", "kmeans:-2", "gng:3", "som:3x1e9"})
    EXPECT_THROW(DiscretizationFromString(bad), InvalidArgument) << bad;
  DiscretizationOptions options;
  options.rows = 30;
  options.columns = 30;
  EXPECT_THROW(Discretize(RandomPoints(100, 2, 1), options), InvalidArgument);  // 900 > 100
}

TEST(ComponentLabels, MatchesReachabilityByBruteForce) {
  std::vector<Arc> arcs = {{0, 1, 1}, {1, 2, 1}, {4, 3, 1}, {6, 6, 1}};
  const Graph g = Graph::Directed(7, arcs);
  std::vector<int> sizes;
  const std::vector<int> label = ComponentLabels(g, &sizes);
  EXPECT_EQ(label, (std::vector<int>{0, 0, 0, 1, 1, 2, 3}));
  EXPECT_EQ(sizes, (std::vector<int>{3, 2, 1, 1}));
}

}  // namespace
}  // namespace ggk
