#include "ggk/core/number_rule.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ggk/core/error.h"

namespace ggk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NumberRule, HoldsAtItsBoundsAsTheyAreOpenOrClosed) {
  const NumberRule closed{1, 64, false, false, true};
  EXPECT_TRUE(closed.Holds(1));
  EXPECT_TRUE(closed.Holds(64));
  EXPECT_FALSE(closed.Holds(0));
  EXPECT_FALSE(closed.Holds(65));
  EXPECT_FALSE(closed.Holds(1.5));  // not an integer
  const NumberRule open{0.0, 1.0, true, true};
  EXPECT_FALSE(open.Holds(0.0));
  EXPECT_FALSE(open.Holds(1.0));
  EXPECT_TRUE(open.Holds(1e-300));
  EXPECT_TRUE(open.Holds(std::nextafter(1.0, 0.0)));
  const NumberRule positive{0.0, kInf, true};
  EXPECT_TRUE(positive.Holds(1e300));
  for (double bad : {std::nan(""), kInf, -kInf}) {
    EXPECT_FALSE(positive.Holds(bad));
    EXPECT_FALSE(open.Holds(bad));
  }
}

TEST(NumberRule, ReadsAsAUserWouldWriteIt) {
  EXPECT_EQ((NumberRule{1, 64, false, false, true}).Text(), "an integer from 1 to 64");
  EXPECT_EQ((NumberRule{1, 1e6, false, false, true}).Text(), "an integer from 1 to 1000000");
  EXPECT_EQ((NumberRule{0.0, 1.0, true, true}).Text(), "greater than 0 and less than 1");
  EXPECT_EQ((NumberRule{0.0, 1.0, false, true}).Text(), "at least 0 and less than 1");
  EXPECT_EQ((NumberRule{0.0, kInf, true}).Text(), "greater than 0");
  EXPECT_EQ((NumberRule{1e-100, 1e100}).Text(), "from 1e-100 to 1e+100");
  EXPECT_EQ((NumberRule{-kInf, kInf}).Text(), "finite");
  constexpr NumberRule kLevels{1, 64, false, false, true};
  EXPECT_THAT([&] { kLevels.Check(65, "levels"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::StrEq("levels = 65 must be an integer from 1 to 64")));
}

}  // namespace
}  // namespace ggk
