#include "ggk/bases/geodesic_gaussian_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ggk/bases/kernel_distances.h"
#include "ggk/bases/ordinary_gaussian_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/sample_graph.h"
#include "testing/graph_oracles.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

TEST(GeodesicGaussianBasis, EqualsTheGaussianOfPathDistanceExactly) {
  // Path 0 - 1 - ... - 9 plus the isolated node 10; weights 1.5 so BFS is not used.
  std::vector<Arc> edges;
  for (NodeId v = 0; v + 1 < 10; ++v) edges.push_back({v, v + 1, 1.5});
  const Graph path = Graph::Undirected(11, edges);
  GeodesicGaussianBasis::Options options;
  options.sigma = 2.0;
  const GeodesicGaussianBasis basis(path, {3, 9}, options);
  ASSERT_EQ(basis.num_features(), 2);
  for (int s = 0; s < 10; ++s) {
    for (int j = 0; j < 2; ++j) {
      const double d = 1.5 * std::abs(s - basis.centers()[j]);
      EXPECT_EQ(basis.values()(s, j), std::exp(-(d * d) / (2.0 * 2.0 * 2.0))) << s << " " << j;
    }
  }
  EXPECT_EQ(basis.values()(10, 0), 0.0);  // unreachable: exactly 0
  EXPECT_EQ(basis.values()(10, 1), 0.0);
  EXPECT_EQ(basis.values()(3, 0), 1.0);
}

TEST(GeodesicGaussianBasis, MeasuresTheDistanceTowardTheCenterOnDirectedGraphs) {
  const Graph chain = Graph::Directed(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  GeodesicGaussianBasis::Options options;
  options.sigma = 1.0;
  const GeodesicGaussianBasis basis(chain, {2}, options);
  EXPECT_EQ(basis.values()(0, 0), std::exp(-2.0));  // SP(0, 2) = 2
  EXPECT_EQ(basis.values()(1, 0), std::exp(-0.5));
}

// The paper's point (Figure 2): a GGK next to the partition does not leak across the wall.
TEST(GeodesicGaussianBasis, DoesNotLeakAcrossTheWallWhileTheOrdinaryKernelDoes) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("two_room"));
  Rng rng = Rng::ForStream(1, 0, StreamPurpose::kSampling);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 20;
  protocol.walk_length = 500;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const Graph graph = BuildSampleGraph(samples, maze);
  const StateId center = maze.StateAt(10, 8);  // left of the partition at x = 11
  GeodesicGaussianBasis::Options options;
  options.sigma = 1.0;
  const GeodesicGaussianBasis ggk(graph, {center}, options);
  const OrdinaryGaussianBasis ogk(maze, {center}, 1.0);
  double ggk_far_side = 0.0;
  double ogk_far_side = 0.0;
  for (StateId s = 0; s < maze.num_states(); ++s) {
    if (maze.x(s) >= 12 && maze.y(s) <= 14) {
      ggk_far_side = std::max(ggk_far_side, ggk.values()(s, 0));
      ogk_far_side = std::max(ogk_far_side, ogk.values()(s, 0));
    }
  }
  EXPECT_LT(ggk_far_side, 1e-6);
  EXPECT_GT(ogk_far_side, 0.1);  // exp(-4 / 2) at (12, 8)
  // Along the maze the GGK is a smooth function of the distance: 1 step away it is exp(-1/2).
  EXPECT_EQ(ggk.values()(maze.StateAt(9, 8), 0), std::exp(-0.5));
}

TEST(GeodesicGaussianBasis, EveryEngineGivesTheSameValues) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("three_room"));
  const Graph graph = BuildGridGraph(maze);
  GeodesicGaussianBasis::Options options;
  options.sigma = 3.0;
  const GeodesicGaussianBasis reference(graph, {0, 40, 91}, options);
  for (auto engine : {ShortestPathAlgorithm::kNaive, ShortestPathAlgorithm::kFibonacciHeap,
                      ShortestPathAlgorithm::kBinaryHeapLazy, ShortestPathAlgorithm::kAlt}) {
    options.automatic_engine = false;
    options.engine = engine;
    EXPECT_EQ(GeodesicGaussianBasis(graph, {0, 40, 91}, options).values(), reference.values())
        << ToString(engine);
  }
}

// The automatic engine takes multi-source BFS only on symmetric unit-weight graphs, for at least
// kMultiBfsMinCenters centers, when the first center's eccentricity is at most
// kMultiBfsMaxEccentricity; the distances are Floyd-Warshall's whichever engine runs.
TEST(GeodesicDistances, AutomaticEngineTakesMultiBfsOnlyWhereTheWavesOverlap) {
  using Options = GeodesicDistanceOptions;
  const Options automatic;
  Rng rng(4);
  testing::RandomGraphSpec spec;
  spec.num_nodes = 300;
  spec.num_arcs = 1500;
  spec.unit = true;
  const std::vector<Arc> arcs = testing::RandomArcs(spec, rng);
  const Graph small_world = Graph::Undirected(300, arcs);
  std::vector<StateId> centers;
  for (int j = 0; j < Options::kMultiBfsMinCenters; ++j) centers.push_back(7 * j);
  EXPECT_EQ(automatic.ChooseEngine(small_world, centers), ShortestPathAlgorithm::kMultiBfs);
  const Eigen::MatrixXd d = GeodesicDistances(small_world, centers, automatic);
  const std::vector<double> oracle = testing::FloydWarshall(300, arcs, /*directed=*/false);
  std::int64_t wrong = 0;
  for (std::size_t j = 0; j < centers.size(); ++j) {
    for (int s = 0; s < 300; ++s)
      wrong += d(s, static_cast<Eigen::Index>(j)) == oracle[s * 300 + centers[j]] ? 0 : 1;
  }
  EXPECT_EQ(wrong, 0);
  const std::vector<StateId> fewer(centers.begin(), centers.end() - 1);
  EXPECT_EQ(automatic.ChooseEngine(small_world, fewer), ShortestPathAlgorithm::kBfs);
  EXPECT_EQ(automatic.ChooseEngine(Graph::Directed(300, arcs), centers),
            ShortestPathAlgorithm::kBfs);
  // A path from node 0: eccentricity n - 1, so the bound decides between n = 25 and n = 26.
  const auto path = [](int n) {
    std::vector<Arc> steps;
    for (int v = 0; v + 1 < n; ++v) steps.push_back({NodeId(v), NodeId(v + 1), 1.0});
    return Graph::Undirected(static_cast<NodeId>(n), std::move(steps));
  };
  const std::vector<StateId> at_zero(Options::kMultiBfsMinCenters, 0);
  EXPECT_EQ(automatic.ChooseEngine(path(Options::kMultiBfsMaxEccentricity + 1), at_zero),
            ShortestPathAlgorithm::kMultiBfs);
  EXPECT_EQ(automatic.ChooseEngine(path(Options::kMultiBfsMaxEccentricity + 2), at_zero),
            ShortestPathAlgorithm::kBfs);
  const Graph weighted = Graph::Undirected(3, {{0, 1, 2.0}, {1, 2, 1.0}});
  EXPECT_EQ(automatic.ChooseEngine(weighted, at_zero), ShortestPathAlgorithm::kBinaryHeap);
}

TEST(GeodesicGaussianBasis, RejectsBadArguments) {
  const Graph graph = Graph::Undirected(3, {{0, 1, 1.0}});
  GeodesicGaussianBasis::Options options;
  options.sigma = 0.0;
  EXPECT_THROW(GeodesicGaussianBasis(graph, {0}, options), InvalidArgument);
  options.sigma = std::numeric_limits<double>::infinity();
  EXPECT_THROW(GeodesicGaussianBasis(graph, {0}, options), InvalidArgument);
  options.sigma = 1.0;
  EXPECT_THROW(GeodesicGaussianBasis(graph, {}, options), InvalidArgument);
  try {
    GeodesicGaussianBasis(graph, {5}, options);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("center 5 is outside [0, 3)"));
  }
  const GridWorld maze = GridWorld::FromString("..G\n", "corridor");
  EXPECT_THROW(OrdinaryGaussianBasis(maze, {0}, -1.0), InvalidArgument);
}

TEST(OrdinaryGaussianBasis, IsTheGaussianOfEuclideanDistance) {
  const GridWorld maze = GridWorld::FromString("...\n.#.\n..G\n", "ring");
  const OrdinaryGaussianBasis ogk(maze, {maze.StateAt(1, 1)}, 1.5);
  for (StateId s = 0; s < maze.num_states(); ++s) {
    const double dx = maze.x(s) - 1.0;
    const double dy = maze.y(s) - 1.0;
    EXPECT_DOUBLE_EQ(ogk.values()(s, 0), std::exp(-(dx * dx + dy * dy) / (2 * 1.5 * 1.5)));
  }
}

// One kernel formula: GGK and OGK are GaussianKernelBasis on their distance tables, bit for bit,
// so a tuned run at a global width learns on exactly the features of the untuned run.
TEST(GaussianKernelBasis, GgkAndOgkAreItsThinWrappers) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("three_room"));
  const Graph graph = BuildGridGraph(maze);
  const std::vector<StateId> centers = {0, 40, 91};
  GeodesicGaussianBasis::Options options;
  options.sigma = 2.5;
  const GeodesicGaussianBasis ggk(graph, centers, options);
  const GaussianKernelBasis same(BasisType::kGeodesicGaussian,
                                 GeodesicDistances(graph, centers, options.distances()),
                                 {2.5, 2.5, 2.5}, centers);
  EXPECT_EQ(ggk.values(), same.values());
  EXPECT_EQ(ggk.distances(), same.distances());
  EXPECT_EQ(ggk.engine(), ShortestPathAlgorithm::kBfs);  // unit weights: the automatic choice
  const OrdinaryGaussianBasis ogk(maze, centers, 2.5);
  const GaussianKernelBasis euclid(BasisType::kOrdinaryGaussian, EuclideanDistances(maze, centers),
                                   {2.5, 2.5, 2.5}, centers);
  EXPECT_EQ(ogk.values(), euclid.values());
  for (StateId s = 0; s < maze.num_states(); ++s) {
    const double dx = maze.x(s) - maze.x(40);
    const double dy = maze.y(s) - maze.y(40);
    EXPECT_EQ(ogk.distances()(s, 1), std::sqrt(dx * dx + dy * dy));
    EXPECT_EQ(ogk.values()(s, 1), GaussianKernel(std::sqrt(dx * dx + dy * dy), 2.5));
  }
}

TEST(GaussianKernelBasis, ExtremeWidthsNeverGiveNaN) {
  const Eigen::MatrixXd d =
      (Eigen::MatrixXd(4, 1) << 0.0, 1.0, 1e200, std::numeric_limits<double>::infinity())
          .finished();
  for (double sigma : {kMinKernelWidth, 1.0, kMaxKernelWidth}) {
    const GaussianKernelBasis basis(BasisType::kGeodesicGaussian, d, {sigma}, {0});
    EXPECT_EQ(basis.values()(0, 0), 1.0) << sigma;
    EXPECT_EQ(basis.values()(3, 0), 0.0) << sigma;
    EXPECT_FALSE(basis.values().hasNaN()) << sigma;
  }
  EXPECT_EQ(
      GaussianKernelBasis(BasisType::kGeodesicGaussian, d, {kMaxKernelWidth}, {0}).values()(1, 0),
      1.0);
  for (double sigma : {1e-300, 1e300, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THAT([&] { GaussianKernelBasis(BasisType::kGeodesicGaussian, d, {sigma}, {0}); },
                ::testing::ThrowsMessage<InvalidArgument>(
                    ::testing::HasSubstr("must be between 1e-100 and 1e+100")))
        << sigma;
  }
}

// Compact support C: the sparse basis equals the full kernel bit for bit wherever the distance
// (the full basis' own table, itself checked against the closed form above) is at most C sigma,
// and is 0 beyond; the same for every thread count.
TEST(CompactSupport, CutsTheFullKernelsAtCSigma) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("three_room"));
  Rng rng(3);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 20;
  protocol.walk_length = 200;
  const SampleSet samples = RandomWalkSampler(protocol).Sample(maze, rng);
  const Graph graph = BuildSampleGraph(samples, maze);
  const std::vector<StateId> centers = {0, 17, 40, 90, maze.goals()[0]};
  for (const double support : {0.5, 1.0, 2.5}) {
    GeodesicGaussianBasis::Options options;
    options.sigma = 3.0;
    const GeodesicGaussianBasis full(graph, centers, options);
    options.support = support;
    const GeodesicGaussianBasis cut(graph, centers, options);
    options.num_threads = 3;
    const GeodesicGaussianBasis threaded(graph, centers, options);
    ASSERT_TRUE(cut.is_sparse());
    ASSERT_FALSE(full.is_sparse());
    EXPECT_EQ(cut.support(), support);
    std::int64_t kept = 0;
    for (StateId s = 0; s < maze.num_states(); ++s) {
      for (int j = 0; j < cut.num_features(); ++j) {
        const bool inside = full.distances()(s, j) <= support * 3.0;
        kept += inside ? 1 : 0;
        ASSERT_EQ(cut.Value(s, j), inside ? full.values()(s, j) : 0.0) << support << " " << s;
        ASSERT_EQ(threaded.Value(s, j), cut.Value(s, j));
      }
    }
    EXPECT_EQ(cut.num_nonzeros(), kept);
    EXPECT_LT(kept, static_cast<std::int64_t>(maze.num_states()) * cut.num_features());
    EXPECT_EQ(cut.DenseValues().row(17), cut.Row(17).transpose());
  }
}

TEST(CompactSupport, OrdinaryKernelsCutAtCSigmaToo) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const std::vector<StateId> centers = {0, 10, 30};
  const OrdinaryGaussianBasis full(maze, centers, 2.0);
  const OrdinaryGaussianBasis cut(maze, centers, 2.0, 1.5);
  ASSERT_TRUE(cut.is_sparse());
  for (StateId s = 0; s < maze.num_states(); ++s) {
    for (int j = 0; j < 3; ++j) {
      const bool inside = full.distances()(s, j) <= 3.0;
      ASSERT_EQ(cut.Value(s, j), inside ? full.values()(s, j) : 0.0);
    }
  }
}

TEST(CompactSupport, RefusesASupportThatIsNotPositive) {
  const Graph path = Graph::Undirected(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  for (const double support : {0.0, -1.0, std::nan("")}) {
    GeodesicGaussianBasis::Options options;
    options.support = support;
    EXPECT_THROW(GeodesicGaussianBasis(path, {0}, options), InvalidArgument);
  }
}

}  // namespace
}  // namespace ggk
