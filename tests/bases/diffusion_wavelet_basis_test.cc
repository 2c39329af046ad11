#include "ggk/bases/diffusion_wavelet_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/domains/random_maze.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

double OrthonormalityError(const Eigen::MatrixXd& v) {
  return (v.transpose() * v - Eigen::MatrixXd::Identity(v.cols(), v.cols())).cwiseAbs().maxCoeff();
}

class TwoRoomWavelets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const GridWorld maze = GridWorld::FromFile(testing::MazePath("two_room"));
    DiffusionWaveletBasis::Options options;
    options.num_features = 40;
    options.levels = 10;
    options.precision = 1e-10;
    options.keep_levels = true;
    basis_ = new DiffusionWaveletBasis(BuildGridGraph(maze), options);
  }
  static void TearDownTestSuite() { delete basis_; }
  static DiffusionWaveletBasis* basis_;
};
DiffusionWaveletBasis* TwoRoomWavelets::basis_ = nullptr;

TEST_F(TwoRoomWavelets, LevelSizesMatchTheIndependentImplementations) {
  // Two independent implementations gave 326 326 326 290 214 133 78 46 26 18 and
  // 326 326 326 290 215 134 80 46 26 18; columns near the threshold fall either way.
  const std::vector<int> reference = {326, 326, 326, 290, 214, 133, 78, 46, 26, 18};
  const std::vector<int> sizes = basis_->level_sizes();
  ASSERT_EQ(sizes.size(), reference.size());
  for (std::size_t j = 0; j < sizes.size(); ++j) {
    EXPECT_LE(std::abs(sizes[j] - reference[j]), 5) << "level " << j + 1 << ": " << sizes[j];
  }
  int expected_dictionary = 326;
  for (std::size_t j = 0; j + 1 < sizes.size(); ++j) expected_dictionary += sizes[j];
  EXPECT_EQ(basis_->dictionary_size(), expected_dictionary);
}

TEST_F(TwoRoomWavelets, EachLevelIsOrthonormalAndCapturesItsOperator) {
  for (const auto& level : basis_->levels()) {
    EXPECT_LT(OrthonormalityError(level.scaling), 1e-8);
    if (level.num_wavelets > 0) {
      EXPECT_LT(OrthonormalityError(level.wavelets), 1e-8);
    }
    // ||M_j - Q_j Q_j^T M_j||: every column's residual is below the precision, up to rounding.
    const Eigen::MatrixXd residual =
        level.operator_matrix - level.q * (level.q.transpose() * level.operator_matrix);
    EXPECT_LT(residual.colwise().norm().maxCoeff(), 10 * 1e-10);
  }
}

TEST_F(TwoRoomWavelets, WaveletsAndCoarsestScalingFunctionsFormAnOrthonormalBasis) {
  Eigen::MatrixXd all(326, 0);
  for (const auto& level : basis_->levels()) {
    all.conservativeResize(Eigen::NoChange, all.cols() + level.wavelets.cols());
    all.rightCols(level.wavelets.cols()) = level.wavelets;
  }
  const auto& top = basis_->levels().back().scaling;
  all.conservativeResize(Eigen::NoChange, all.cols() + top.cols());
  all.rightCols(top.cols()) = top;
  ASSERT_EQ(all.cols(), 326);
  EXPECT_LT(OrthonormalityError(all), 1e-8);
}

TEST_F(TwoRoomWavelets, SelectsTheMostGlobalFunctionsFirst) {
  const auto& selected = basis_->selected();
  ASSERT_EQ(selected.size(), 40u);
  const int top = static_cast<int>(basis_->levels().size());
  const int coarsest = basis_->levels().back().num_scaling;
  for (int i = 0; i < 40; ++i) {
    if (i < coarsest) {
      EXPECT_EQ(selected[i].kind, DiffusionWaveletBasis::Kind::kScaling);
      EXPECT_EQ(selected[i].level, top);
    } else {
      EXPECT_EQ(selected[i].kind, DiffusionWaveletBasis::Kind::kWavelet);
      EXPECT_GE(selected[i - 1].level, selected[i].level);
    }
  }
  EXPECT_EQ(basis_->values().leftCols(coarsest), basis_->levels().back().scaling);
}

// The oracle of the spectral construction: T = D^-1/2 W D^-1/2 built densely here, its dense
// eigendecomposition, and the level sizes #{|lambda|^(2^(j-1)) >= precision}.
struct DenseSpectrum {
  explicit DenseSpectrum(const Graph& graph) {
    const auto n = static_cast<Eigen::Index>(graph.num_nodes());
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
    for (const Arc& arc : graph.arcs()) w(arc.tail, arc.head) = w(arc.head, arc.tail) = 1.0;
    const Eigen::VectorXd d = w.rowwise().sum();
    t = d.cwiseSqrt().cwiseInverse().asDiagonal() * w * d.cwiseSqrt().cwiseInverse().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(t);
    lambda = solver.eigenvalues();
    vectors = solver.eigenvectors();
  }
  int Size(int level, double precision) const {
    const double time = std::ldexp(1.0, level - 1);
    return static_cast<int>((lambda.array().abs().pow(time) >= precision).count());
  }
  // An orthonormal basis of V_j, the eigenvectors with |lambda|^(2^(j-1)) >= precision.
  Eigen::MatrixXd Space(int level, double precision) const {
    const double time = std::ldexp(1.0, level - 1);
    Eigen::MatrixXd v(t.rows(), 0);
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
      if (std::pow(std::abs(lambda[i]), time) >= precision) {
        v.conservativeResize(Eigen::NoChange, v.cols() + 1);
        v.rightCols(1) = vectors.col(i);
      }
    }
    return v;
  }
  Eigen::MatrixXd t;
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;
};

// ||(I - P_B) A||_2 for orthonormal B: how far span(A) leaves span(B).
double Outside(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd r = a - b * (b.transpose() * a);
  return r.cols() == 0 ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXd>(r).singularValues()[0];
}

DiffusionWaveletBasis::Options SpectralOptions(int p, int dense_threshold) {
  DiffusionWaveletBasis::Options options;
  options.num_features = p;
  options.construction = DiffusionWaveletConstruction::kSpectral;
  options.dense_threshold = dense_threshold;
  return options;
}

TEST_F(TwoRoomWavelets, SpectralConstructionBuildsTheCoarseLevelsOfTheSameTree) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("two_room"));
  const Graph graph = BuildGridGraph(maze);
  const DenseSpectrum oracle(graph);
  for (const int threshold : {1000, 0}) {  // the dense eigensolver, then Lanczos on I - T^2
    const DiffusionWaveletBasis spectral(graph, SpectralOptions(40, threshold));
    EXPECT_EQ(spectral.solver(), threshold == 0 ? "lanczos" : "dense");
    // 18 scaling functions of level 10, its 8 wavelets and 14 of level 9's 20: levels 9 and 10.
    ASSERT_EQ(spectral.first_level(), 9);
    const std::vector<int> sizes = spectral.level_sizes();
    const std::vector<int> tree = basis_->level_sizes();
    ASSERT_EQ(sizes.size(), 2u);
    for (int j = 9; j <= 10; ++j) {
      EXPECT_EQ(sizes[j - 9], oracle.Size(j, 1e-10)) << "level " << j;
      EXPECT_LE(std::abs(sizes[j - 9] - tree[j - 1]), 5) << "level " << j << " against the tree";
    }
    EXPECT_LT(OrthonormalityError(spectral.values()), 1e-9);
    // Every function lies in V_8, and the selection holds V_9 = V_10 + W_10 whole.
    EXPECT_LT(Outside(spectral.values(), oracle.Space(8, 1e-10)), 1e-8);
    EXPECT_LT(Outside(oracle.Space(9, 1e-10), spectral.values()), 1e-8);
    // The defining property of the QR tree's levels holds for V_10: every column of T^512
    // leaves the span of the 18 scaling functions by less than the precision.
    Eigen::MatrixXd power = oracle.t;
    for (int k = 0; k < 9; ++k) power = (power * power).eval();
    const Eigen::MatrixXd& top = spectral.levels().back().scaling;
    ASSERT_EQ(top.cols(), sizes.back());
    EXPECT_LT((power - top * (top.transpose() * power)).colwise().norm().maxCoeff(), 1e-10);
    // The first scaling function is the largest column of P_V10 T^512, the diffused delta the
    // pivoted Gram-Schmidt takes first, normalised.
    const Eigen::MatrixXd space = oracle.Space(10, 1e-10);
    const Eigen::MatrixXd diffused = space * (space.transpose() * power);
    Eigen::Index pivot = 0;
    diffused.colwise().norm().maxCoeff(&pivot);
    const Eigen::VectorXd first = diffused.col(pivot).normalized();
    EXPECT_LT(std::min((top.col(0) - first).norm(), (top.col(0) + first).norm()), 1e-8);
  }
}

TEST(DiffusionWaveletBasis, SpectralLanczosPathGivesTheDensePathsFunctions) {
  RandomMazeOptions maze_options;
  maze_options.width = maze_options.height = 28;
  maze_options.wall_probability = 0.25;
  maze_options.seed = 7;
  const GridWorld maze = GridWorld::FromString(GenerateRandomMaze(maze_options), "random");
  const Graph grid = BuildGridGraph(maze);
  // The grid is bipartite (I - T^2 has two blocks); an arc from every 9th state to the state two
  // ids on (mostly the same row, so the same colour) makes odd cycles, so that I - T^2 is one
  // block.
  std::vector<Arc> arcs = grid.arcs();
  for (NodeId v = 0; v + 2 < grid.num_nodes(); v += 9) arcs.push_back({v, v + 2, 1.0});
  for (const Graph& graph : {grid, Graph::Undirected(grid.num_nodes(), arcs)}) {
    const DenseSpectrum oracle(graph);
    for (const int p : {5, 60}) {  // scaling functions only; then wavelets of several levels
      const DiffusionWaveletBasis dense(graph, SpectralOptions(p, 100000));
      const DiffusionWaveletBasis lanczos(graph, SpectralOptions(p, 0));
      ASSERT_EQ(lanczos.solver(), "lanczos");
      ASSERT_EQ(dense.first_level(), lanczos.first_level());
      EXPECT_EQ(dense.level_sizes(), lanczos.level_sizes());
      for (int j = lanczos.first_level(); j <= 10; ++j) {
        EXPECT_EQ(lanczos.level_sizes()[j - lanczos.first_level()], oracle.Size(j, 1e-10));
      }
      // The same subspaces, so the same pivots and the same functions, up to the Lanczos accuracy.
      EXPECT_LT((dense.values() - lanczos.values()).cwiseAbs().maxCoeff(), 1e-6) << "p = " << p;
      EXPECT_LT(OrthonormalityError(lanczos.values()), 1e-9);
    }
  }
}

TEST_F(TwoRoomWavelets, SpectralLevelOneComesFromTheWholeSpectrum) {
  // |lambda| >= 1e-10 cannot be read from mu = 1 - lambda^2: a one-level tree, even with Lanczos
  // asked for, counts K_1 on the dense spectrum.
  const Graph graph = BuildGridGraph(GridWorld::FromFile(testing::MazePath("two_room")));
  DiffusionWaveletBasis::Options options = SpectralOptions(40, 0);
  options.levels = 1;
  const DiffusionWaveletBasis spectral(graph, options);
  EXPECT_EQ(spectral.solver(), "dense");
  EXPECT_EQ(spectral.first_level(), 1);
  EXPECT_EQ(spectral.level_sizes(), std::vector<int>{DenseSpectrum(graph).Size(1, 1e-10)});
  EXPECT_EQ(spectral.level_sizes(), std::vector<int>{basis_->level_sizes().front()});
  EXPECT_LT(OrthonormalityError(spectral.values()), 1e-9);
}

TEST(DiffusionWaveletBasis, SpectralConstructionRefusesLocalFirst) {
  const Graph graph = Graph::Undirected(4, {{0, 1, 1}, {1, 2, 1}, {2, 3, 1}});
  DiffusionWaveletBasis::Options options = SpectralOptions(2, 1000);
  options.order = DiffusionWaveletOrder::kLocalFirst;
  EXPECT_THAT([&] { DiffusionWaveletBasis(graph, options); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("local-first needs the qr-tree construction")));
  EXPECT_THROW(DiffusionWaveletConstructionFromString("wavelet"), InvalidArgument);
  EXPECT_EQ(
      DiffusionWaveletConstructionFromString(ToString(DiffusionWaveletConstruction::kSpectral)),
      DiffusionWaveletConstruction::kSpectral);
}

TEST(DiffusionWaveletBasis, RejectsBadOptions) {
  const Graph graph = Graph::Undirected(3, {{0, 1, 1}, {1, 2, 1}});
  DiffusionWaveletBasis::Options options;
  options.num_features = 4;
  EXPECT_THAT([&] { DiffusionWaveletBasis(graph, options); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("p = 4 functions exceed the 3 states")));
  options.num_features = 2;
  options.precision = 0.0;
  EXPECT_THROW(DiffusionWaveletBasis(graph, options), InvalidArgument);
  options.precision = 1e-10;
  options.levels = 0;
  EXPECT_THROW(DiffusionWaveletBasis(graph, options), InvalidArgument);
  EXPECT_THROW(DiffusionWaveletOrderFromString("middle"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
