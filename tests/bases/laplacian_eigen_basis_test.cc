#include "ggk/bases/laplacian_eigen_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/domains/random_maze.h"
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
  int dense_threshold;  // 0 forces the iterative solver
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
    EXPECT_EQ(basis.solver(), c.dense_threshold == 0 ? "lanczos" : "dense");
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
                         ::testing::Values(Case{"dense", false, 1 << 30}, Case{"lanczos", false, 0},
                                           Case{"dense_normalized", true, 1 << 30},
                                           Case{"lanczos_normalized", true, 0}),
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

// The a x b grid graph P_a x P_b has the Laplacian eigenvalues (2 - 2 cos(pi i / a)) +
// (2 - 2 cos(pi j / b)), i < a, j < b, in closed form. On a square grid most of them are double,
// the case single-vector Lanczos can miss; and 3,600 states span several of the eigensolver's row
// blocks, so its threads share the reorthogonalisation. Every thread count gives the same bits.
TEST(LaplacianEigenBasis, IterativeSolverGivesTheGridsClosedFormSpectrumForAnyThreadCount) {
  const int side = 60;
  std::vector<Arc> arcs;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const auto v = static_cast<NodeId>(y * side + x);
      if (x + 1 < side) arcs.push_back({v, v + 1, 1.0});
      if (y + 1 < side) arcs.push_back({v, static_cast<NodeId>(v + side), 1.0});
    }
  }
  const Graph graph = Graph::Undirected(side * side, arcs);
  std::vector<double> closed_form;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      closed_form.push_back(4.0 - 2.0 * std::cos(M_PI * i / side) -
                            2.0 * std::cos(M_PI * j / side));
    }
  }
  std::sort(closed_form.begin(), closed_form.end());
  const int p = 40;
  Eigen::MatrixXd first;
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    LaplacianEigenBasis::Options options;
    options.num_features = p;
    options.dense_threshold = 0;
    options.num_threads = threads;
    const LaplacianEigenBasis basis(graph, options);
    EXPECT_EQ(basis.solver(), "lanczos");
    for (int k = 0; k < p; ++k) EXPECT_NEAR(basis.eigenvalues()[k], closed_form[k], 1e-9) << k;
    const Eigen::MatrixXd& v = basis.values();
    EXPECT_LT((v.transpose() * v - Eigen::MatrixXd::Identity(p, p)).cwiseAbs().maxCoeff(), 1e-10);
    if (threads == 1) {
      first = v;
    } else {
      EXPECT_EQ(v, first);
    }
  }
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
