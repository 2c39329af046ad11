#include "ggk/solvers/greedy_policy.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "ggk/core/random.h"

namespace ggk {
namespace {

ActionId Greedy(const std::array<double, 4>& q, const std::array<bool, 4>& allowed) {
  return GreedyAction(
      4, [&](ActionId a) { return allowed[a]; }, [&](ActionId a) { return q[a]; });
}

TEST(GreedyAction, LowestIndexWithinTheToleranceOfTheBest) {
  EXPECT_EQ(Greedy({0.1, 0.5, 0.3, 0.5}, {true, true, true, true}), 1);
  EXPECT_EQ(Greedy({0.1, 0.5, 0.3, 0.5}, {true, false, true, true}), 3);
  EXPECT_EQ(Greedy({0.5, 0.5 + 1e-12, 0.0, 0.0}, {true, true, true, true}), 0);
  EXPECT_EQ(Greedy({1, 2, 3, 4}, {false, false, false, false}), kNoAction);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Greedy({-inf, -inf, -inf, -inf}, {false, true, true, false}), 1);
}

// The width tuner's oracle objective used its own rule (keep the first action, switch only when
// another beats it by more than the tolerance), which picks action 2 here; it now shares this
// rule, which picks action 1 (within 1e-9 of the best, lower index), as LSPI does.
TEST(GreedyAction, ChainOfNearTiesResolvesAgainstTheBest) {
  EXPECT_EQ(Greedy({1.0, 1.0 + 0.6e-9, 1.0 + 1.2e-9, 0.0}, {true, true, true, true}), 1);
}

// Against brute force on random values: the chosen action is allowed, within the tolerance of
// the best, and no lower allowed action is.
TEST(GreedyAction, MatchesItsDefinitionOnRandomRows) {
  Rng rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    std::array<double, 4> q{};
    std::array<bool, 4> allowed{};
    for (int a = 0; a < 4; ++a) {
      q[a] = std::round(rng.UniformDouble() * 4) + (rng.UniformDouble() - 0.5) * 2e-9;
      allowed[a] = rng.UniformDouble() < 0.7;
    }
    double best = -std::numeric_limits<double>::infinity();
    bool any = false;
    for (int a = 0; a < 4; ++a) {
      if (allowed[a]) {
        best = std::max(best, q[a]);
        any = true;
      }
    }
    const ActionId chosen = Greedy(q, allowed);
    if (!any) {
      EXPECT_EQ(chosen, kNoAction);
      continue;
    }
    ASSERT_NE(chosen, kNoAction);
    EXPECT_TRUE(allowed[chosen]);
    EXPECT_GE(q[chosen], best - kDefaultTieTolerance);
    for (int a = 0; a < chosen; ++a)
      EXPECT_FALSE(allowed[a] && q[a] >= best - kDefaultTieTolerance);
  }
}

}  // namespace
}  // namespace ggk
