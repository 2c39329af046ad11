#include "ggk/bases/diffusion_wavelet_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/graph/grid_graph.h"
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
