#include "ggk/core/estimated_model.h"

#include <gtest/gtest.h>

#include "ggk/core/error.h"

namespace ggk {
namespace {

TEST(EstimatedModel, CountsTransitionsAndAveragesRewards) {
  SampleSet samples;
  samples.push_back({0, 1, 1.0, 2, false});
  samples.push_back({0, 1, 0.0, 2, false});
  samples.push_back({0, 1, 0.5, 1, true});
  samples.push_back({2, 0, -1.0, 0, false});
  const EstimatedModel model(samples, 3, 2);
  EXPECT_EQ(model.count(0, 1), 3u);
  EXPECT_EQ(model.num_sampled_pairs(), 2u);
  EXPECT_FALSE(model.is_sampled(1, 0));
  EXPECT_TRUE(model.successors(1, 0).empty());
  ASSERT_EQ(model.successors(0, 1).size(), 2u);
  EXPECT_EQ(model.successors(0, 1)[0].next, 1);
  EXPECT_DOUBLE_EQ(model.successors(0, 1)[0].probability, 1.0 / 3);
  EXPECT_DOUBLE_EQ(model.successors(0, 1)[1].probability, 2.0 / 3);
  EXPECT_DOUBLE_EQ(model.reward(0, 1), 0.5);
  EXPECT_EQ(model.reward(2, 0), -1.0);
  EXPECT_THROW(EstimatedModel(samples, 2, 2), InvalidArgument);
}

}  // namespace
}  // namespace ggk
