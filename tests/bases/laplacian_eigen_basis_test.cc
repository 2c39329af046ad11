#include "ggk/bases/laplacian_eigen_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "ggk/core/error.h"
#include "ggk/core/random_maze.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/graph/grid_graph.h"
#include "ggk/graph/sample_graph.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// Dense oracle: L built entry by entry from the graph's arcs, independent of the library's builder.
Eigen::MatrixXd DenseLaplacian(const Graph& graph, bool normalized) {
  const auto n = static_cast<Eigen::Index>(graph.num_nodes());
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  for (const Arc& a : graph.arcs()) w(a.tail, a.head) = w(a.head, a.tail) = 1.0;
  const Eigen::VectorXd d = w.rowwise().sum();
  Eigen::MatrixXd l = Eigen::MatrixXd(d.asDiagonal()) - w;
  if (normalized) {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        l(i, j) =
            d[i] > 0 && d[j] > 0 ? (i == j ? 1.0 : 0.0) - w(i, j) / std::sqrt(d[i] * d[j]) : 0.0;
      }
    }
  }
  return l;
}

struct Case {
  const char* name;
  bool normalized;
  int dense_threshold;  // 0 forces Spectra
};

class LaplacianOnMazes : public ::testing::TestWithParam<Case> {};

TEST_P(LaplacianOnMazes, MatchesTheDenseSolverUpToEigenspaces) {
  const Case c = GetParam();
  for (const char* maze_name : {"sutton", "three_room", "two_room"}) {
    const GridWorld maze = GridWorld::FromFile(testing::MazePath(maze_name));
    Rng rng(11);
    RandomWalkSampler::Options protocol;
    protocol.num_walks = 20;
    protocol.walk_length = 300;
    const Graph graph = BuildSampleGraph(RandomWalkSampler(protocol).Sample(maze, rng), maze);
    LaplacianEigenBasis::Options options;
    options.num_features = 20;
    options.normalized = c.normalized;
    options.dense_threshold = c.dense_threshold;
    const LaplacianEigenBasis basis(graph, options);
    EXPECT_EQ(basis.solver(), c.dense_threshold == 0 ? "spectra" : "dense");
    const Eigen::MatrixXd l = DenseLaplacian(graph, c.normalized);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> oracle(l);
    const Eigen::MatrixXd& v = basis.values();
    // Orthonormal, residuals small, eigenvalues equal to the oracle's.
    EXPECT_LT((v.transpose() * v - Eigen::MatrixXd::Identity(20, 20)).cwiseAbs().maxCoeff(), 1e-10)
        << maze_name;
    for (int j = 0; j < 20; ++j) {
      const double lambda = basis.eigenvalues()[j];
      EXPECT_LT((l * v.col(j) - lambda * v.col(j)).norm(), 1e-8) << maze_name << " " << j;
      EXPECT_NEAR(lambda, oracle.eigenvalues()[j], 1e-9) << maze_name << " " << j;
      if (j > 0) {
        EXPECT_LE(basis.eigenvalues()[j - 1], lambda);
      }
      // Each vector lies in the oracle's eigenspace of its eigenvalue (repeated eigenvalues of
      // grids make individual vectors arbitrary; subspaces are not).
      Eigen::MatrixXd space(l.rows(), 0);
      for (Eigen::Index k = 0; k < l.rows(); ++k) {
        if (std::abs(oracle.eigenvalues()[k] - lambda) < 1e-7) {
          space.conservativeResize(Eigen::NoChange, space.cols() + 1);
          space.col(space.cols() - 1) = oracle.eigenvectors().col(k);
        }
      }
      ASSERT_GT(space.cols(), 0);
      EXPECT_LT((v.col(j) - space * (space.transpose() * v.col(j))).norm(), 1e-6)
          << maze_name << " " << j;
      // Sign convention: the largest-magnitude entry is positive.
      Eigen::Index largest = 0;
      v.col(j).cwiseAbs().maxCoeff(&largest);
      EXPECT_GT(v(largest, j), 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, LaplacianOnMazes,
                         ::testing::Values(Case{"dense", false, 1 << 30}, Case{"spectra", false, 0},
                                           Case{"dense_normalized", true, 1 << 30},
                                           Case{"spectra_normalized", true, 0}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(LaplacianEigenBasis, HasOneZeroEigenvaluePerComponent) {
  // Two paths and an isolated node: three components, three zero eigenvalues, and the isolated
  // node's indicator among the eigenvectors.
  const Graph graph = Graph::Undirected(7, {{0, 1, 1}, {1, 2, 1}, {3, 4, 1}, {4, 5, 1}});
  LaplacianEigenBasis::Options options;
  options.num_features = 4;
  const LaplacianEigenBasis basis(graph, options);
  EXPECT_NEAR(basis.eigenvalues()[0], 0.0, 1e-12);
  EXPECT_NEAR(basis.eigenvalues()[2], 0.0, 1e-12);
  EXPECT_GT(basis.eigenvalues()[3], 0.5);
  double isolated = 0.0;
  for (int j = 0; j < 3; ++j) isolated += basis.values()(6, j) * basis.values()(6, j);
  EXPECT_NEAR(isolated, 1.0, 1e-10);  // e_6 lies in the span of the three null vectors
}

TEST(LaplacianEigenBasis, RejectsBadOptions) {
  const Graph graph = Graph::Undirected(3, {{0, 1, 1}, {1, 2, 1}});
  LaplacianEigenBasis::Options options;
  options.num_features = 4;
  EXPECT_THAT([&] { LaplacianEigenBasis(graph, options); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("p = 4 eigenvectors exceed the 3 states")));
  options.num_features = 2;
  options.shift = 0.0;
  EXPECT_THAT([&] { LaplacianEigenBasis(graph, options); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("shift = 0 must be finite and < 0")));
  options.shift = -1e-3;
  options.num_features = 0;
  EXPECT_THROW(LaplacianEigenBasis(graph, options), InvalidArgument);
}

}  // namespace
}  // namespace ggk
