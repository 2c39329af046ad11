#include "ggk/bases/state_action_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/tabular_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/graph/sample_graph.h"
#include "testing/dense_copy_basis.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

class Features : public ::testing::Test {
 protected:
  void SetUp() override {
    Rng rng(6);
    RandomWalkSampler::Options protocol;
    protocol.num_walks = 10;
    protocol.walk_length = 100;
    samples_ = RandomWalkSampler(protocol).Sample(maze_, rng);
    GeodesicGaussianBasis::Options options;
    options.sigma = 2.0;
    basis_ = std::make_shared<GeodesicGaussianBasis>(
        BuildSampleGraph(samples_, maze_), std::vector<StateId>{maze_.goals()[0], 3, 20, 33},
        options);
  }
  GridWorld maze_ = GridWorld::FromFile(testing::MazePath("sutton"));
  SampleSet samples_;
  std::shared_ptr<GeodesicGaussianBasis> basis_;
};

TEST_F(Features, ShiftEqualsTheEstimatedModelTimesTheKernelMatrix) {
  const EstimatedModel model(samples_, maze_.num_states(), 4);
  const StateActionBasis shift(basis_, 4, ActionExtension::kShift, &model);
  // Dense oracle: P-hat_a as an n x n matrix from raw counts, times K (n x p).
  const int n = maze_.num_states();
  for (ActionId a = 0; a < 4; ++a) {
    Eigen::MatrixXd counts = Eigen::MatrixXd::Zero(n, n);
    for (const Sample& x : samples_) {
      if (x.a == a) counts(x.s, x.s_next) += 1.0;
    }
    for (StateId s = 0; s < n; ++s) {
      const double total = counts.row(s).sum();
      const Eigen::VectorXd expected =
          total > 0 ? Eigen::VectorXd((counts.row(s) / total) * basis_->values())
                    : Eigen::VectorXd(basis_->values().row(s).transpose());  // copy fallback
      EXPECT_LT((shift.Block(s, a) - expected).cwiseAbs().maxCoeff(), 1e-14) << s << " " << a;
    }
  }
}

TEST_F(Features, LayoutFollowsEquationFourteen) {
  const StateActionBasis copy(basis_, 4, ActionExtension::kCopy);
  EXPECT_EQ(copy.num_features(), 16);
  const Eigen::VectorXd phi = copy.Features(5, GridWorld::kLeft);
  for (int j = 0; j < 4; ++j) {
    for (ActionId a = 0; a < 4; ++a) {
      // Paper index i + (j - 1) m with 1-based i, j is a + j m with 0-based a, j.
      EXPECT_EQ(phi[a + j * 4], a == GridWorld::kLeft ? basis_->values()(5, j) : 0.0);
    }
  }
}

TEST_F(Features, AssembleBuildsBlockRowsAndZeroRowsForAbsorbingSamples) {
  const EstimatedModel model(samples_, maze_.num_states(), 4);
  const StateActionBasis shift(basis_, 4, ActionExtension::kShift, &model);
  std::vector<StateId> states;
  std::vector<ActionId> actions;
  for (const Sample& x : samples_) {
    states.push_back(x.s_next);
    actions.push_back(x.absorbing ? kNoAction : static_cast<ActionId>((x.s_next + 1) % 4));
  }
  const BlockFeatures features = shift.Assemble(states, actions);
  const Eigen::MatrixXd dense = features.ToDense();
  ASSERT_EQ(dense.rows(), static_cast<Eigen::Index>(samples_.size()));
  ASSERT_EQ(dense.cols(), 16);
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const Eigen::VectorXd expected =
        actions[i] == kNoAction ? Eigen::VectorXd::Zero(16) : shift.Features(states[i], actions[i]);
    EXPECT_EQ(Eigen::VectorXd(dense.row(static_cast<Eigen::Index>(i)).transpose()), expected) << i;
  }
}

TEST_F(Features, ShiftNeedsAModel) {
  EXPECT_THROW(StateActionBasis(basis_, 4, ActionExtension::kShift), InvalidArgument);
  const EstimatedModel wrong(samples_, maze_.num_states() + 1, 4);
  EXPECT_THROW(StateActionBasis(basis_, 4, ActionExtension::kShift, &wrong), InvalidArgument);
  EXPECT_THROW(ActionExtensionFromString("mirror"), InvalidArgument);
}

// A sparse state basis (compact-support GGK, tabular) gives, in both extensions, the same
// blocks, dot products and assembled rows as a dense copy of its values.
TEST_F(Features, SparseBasesGiveTheBlocksOfTheirDenseCopy) {
  const EstimatedModel model(samples_, maze_.num_states(), 4);
  GeodesicGaussianBasis::Options options;
  options.sigma = 2.0;
  options.support = 2.0;
  std::vector<std::shared_ptr<const StateBasis>> bases = {
      std::make_shared<GeodesicGaussianBasis>(BuildSampleGraph(samples_, maze_),
                                              std::vector<StateId>{maze_.goals()[0], 3, 20, 33},
                                              options),
      std::make_shared<TabularBasis>(maze_.num_states())};
  std::vector<StateId> states;
  std::vector<ActionId> actions;
  for (const Sample& x : samples_) {
    states.push_back(x.s);
    actions.push_back(x.absorbing ? kNoAction : x.a);
  }
  for (const auto& sparse : bases) {
    ASSERT_TRUE(sparse->is_sparse());
    const auto dense = std::make_shared<testing::DenseCopyBasis>(*sparse);
    for (const ActionExtension extension : {ActionExtension::kCopy, ActionExtension::kShift}) {
      const StateActionBasis a(sparse, 4, extension, &model);
      const StateActionBasis b(dense, 4, extension, &model);
      ASSERT_TRUE(a.is_sparse());
      ASSERT_FALSE(b.is_sparse());
      const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(a.num_state_features(), -1.0, 2.0);
      for (StateId s = 0; s < maze_.num_states(); ++s) {
        for (ActionId x = 0; x < 4; ++x) {
          ASSERT_EQ(a.Block(s, x), b.Block(s, x));
          ASSERT_NEAR(a.BlockDot(s, x, w), b.BlockDot(s, x, w), 1e-14);
          ASSERT_EQ(a.Features(s, x), b.Features(s, x));
        }
      }
      const BlockFeatures fa = a.Assemble(states, actions);
      const BlockFeatures fb = b.Assemble(states, actions);
      ASSERT_TRUE(fa.sparse);
      EXPECT_EQ(fa.ToDense(), fb.ToDense());
      EXPECT_EQ(fa.num_features(), fb.num_features());
    }
  }
}

}  // namespace
}  // namespace ggk
