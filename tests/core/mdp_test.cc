#include "ggk/core/mdp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ggk/core/error.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

// A two-state, two-action MDP: action 0 stays, action 1 switches; state 1 disallows action 1.
struct Parts {
  std::vector<Mdp::TransitionMatrix> p;
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(2, 2);
  std::vector<std::uint8_t> allowed = {1, 1, 1, 0};
  double gamma = 0.9;
  Parts() {
    p.assign(2, Mdp::TransitionMatrix(2, 2));
    p[0].insert(0, 0) = 1.0;
    p[0].insert(1, 1) = 1.0;
    p[1].insert(0, 1) = 1.0;
  }
  Mdp Build() { return Mdp(p, r, allowed, gamma); }
};

std::string ErrorOf(Parts parts) {
  try {
    parts.Build();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no error";
}

TEST(Mdp, AcceptsValidModel) {
  Parts parts;
  const Mdp mdp = parts.Build();
  EXPECT_EQ(mdp.num_states(), 2);
  EXPECT_EQ(mdp.num_actions(), 2);
  EXPECT_TRUE(mdp.is_allowed(0, 1));
  EXPECT_FALSE(mdp.is_allowed(1, 1));
  EXPECT_EQ(mdp.num_allowed(1), 1);
  EXPECT_FALSE(mdp.is_terminal(1));
  EXPECT_EQ(mdp.num_transitions(), 3u);
  EXPECT_EQ(mdp.transition_memory_bytes(), 3u * 12 + 2u * 3 * 4);
}

TEST(Mdp, RejectsGammaOutsideHalfOpenUnitInterval) {
  Parts parts;
  parts.gamma = 1.0;
  EXPECT_THAT(ErrorOf(parts), HasSubstr("gamma = 1"));
  parts.gamma = -0.1;
  EXPECT_THAT(ErrorOf(parts), HasSubstr("outside [0, 1)"));
  parts.gamma = std::nan("");
  EXPECT_THAT(ErrorOf(parts), HasSubstr("gamma"));
}

TEST(Mdp, RejectsRowThatDoesNotSumToOne) {
  Parts parts;
  parts.p[1].coeffRef(0, 1) = 0.9;
  EXPECT_THAT(ErrorOf(parts), HasSubstr("(state 0, action 1) sum to 0.9"));
  parts.p[1].coeffRef(0, 1) = 1.0 - 1e-10;
  EXPECT_THAT(ErrorOf(parts), HasSubstr("within 1e-12"));
}

TEST(Mdp, RejectsProbabilityOutsideUnitInterval) {
  Parts parts;
  parts.p[1].coeffRef(0, 1) = 1.5;
  parts.p[1].coeffRef(0, 0) = -0.5;
  EXPECT_THAT(ErrorOf(parts), HasSubstr("outside [0, 1]"));
}

TEST(Mdp, RejectsNonFiniteReward) {
  Parts parts;
  parts.r(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ErrorOf(parts), HasSubstr("R(1, 0) = inf is not finite"));
}

TEST(Mdp, RejectsTransitionsOfDisallowedPair) {
  Parts parts;
  parts.p[1].insert(1, 0) = 1.0;
  EXPECT_THAT(ErrorOf(parts), HasSubstr("disallowed pair (state 1, action 1)"));
}

TEST(Mdp, RejectsInconsistentSizes) {
  Parts parts;
  parts.allowed.pop_back();
  EXPECT_THAT(ErrorOf(parts), HasSubstr("allowed mask has 3 entries"));
  Parts other;
  other.r = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_THAT(ErrorOf(other), HasSubstr("reward has 3 columns"));
  Parts third;
  third.p[0] = Mdp::TransitionMatrix(3, 3);
  EXPECT_THAT(ErrorOf(third), HasSubstr("is 3 x 3, expected 2 x 2"));
}

TEST(Mdp, StateWithoutAllowedActionsIsTerminal) {
  Parts parts;
  parts.allowed = {1, 1, 0, 0};
  parts.p[0] = Mdp::TransitionMatrix(2, 2);
  parts.p[0].insert(0, 0) = 1.0;
  const Mdp mdp = parts.Build();
  EXPECT_TRUE(mdp.is_terminal(1));
  EXPECT_FALSE(mdp.is_terminal(0));
}

}  // namespace
}  // namespace ggk
