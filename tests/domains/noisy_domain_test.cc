// Slip and teleport noise (issue 34): the exact model against Monte-Carlo estimates of the
// sampled transitions, the spec suffix that names the noise, and the metrics that stay exact.

#include "ggk/domains/noisy_domain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "ggk/core/error.h"
#include "ggk/domains/chain_walk.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/grid_world.h"
#include "ggk/domains/mountain_car.h"
#include "ggk/domains/noisy_observations.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// A room with a wall stub: corners with two moves, walls beside cells, one goal.
constexpr char kMaze[] =
    "....G\n"
    ".#...\n"
    ".#.#.\n"
    "S....\n";

std::unique_ptr<Domain> Maze(GoalConvention convention = GoalConvention::kAbsorbing) {
  GridWorld::Options options;
  options.goal_convention = convention;
  return std::make_unique<GridWorld>(GridWorld::FromString(kMaze, "room", options));
}

// For every allowed pair, 20000 sampled steps against the model's row: each outcome's frequency
// within 5 standard errors of its probability (binomial), no outcome outside the row, and the
// mean reward within 5 standard errors of R(s, a).
void ExpectStepsMatchTheModel(const NoisyDomain& domain) {
  const Mdp mdp = domain.TrueMdp(0.9);
  Rng rng(11);
  constexpr int kDraws = 20000;
  for (StateId s = 0; s < domain.num_states(); ++s) {
    for (ActionId a = 0; a < domain.num_actions(); ++a) {
      ASSERT_EQ(mdp.is_allowed(s, a), domain.IsAllowed(s, a));
      if (!domain.IsAllowed(s, a)) continue;
      std::map<StateId, int> counts;
      double reward = 0.0;
      for (int i = 0; i < kDraws; ++i) {
        const Transition t = domain.Step(s, a, rng);
        ASSERT_TRUE(domain.CanProduce(s, a, t)) << s << " " << a << " -> " << t.next;
        ++counts[t.next];
        reward += t.reward;
      }
      std::map<StateId, double> row;
      for (Mdp::TransitionMatrix::InnerIterator it(mdp.transitions(a), s); it; ++it)
        row[static_cast<StateId>(it.col())] += it.value();
      for (const auto& [next, count] : counts)
        EXPECT_GT(row[next], 0.0) << "sampled " << s << " -> " << next << " the model forbids";
      for (const auto& [next, p] : row) {
        const double frequency = static_cast<double>(counts[next]) / kDraws;
        EXPECT_NEAR(frequency, p, 5.0 * std::sqrt(p * (1.0 - p) / kDraws) + 1e-12)
            << "state " << s << " action " << a << " next " << next;
      }
      const double r = mdp.reward(s, a);
      EXPECT_NEAR(reward / kDraws, r, 5.0 * std::sqrt(r * (1.0 - r) / kDraws) + 1e-12);
    }
  }
}

TEST(NoisyDomain, SlipAndTeleportStepsMatchTheExactModel) {
  ExpectStepsMatchTheModel(NoisyDomain(Maze(), {0.2, 0.05}));
}

TEST(NoisyDomain, SlipAloneUnderTheContinuingConventionMatchesTheModel) {
  ExpectStepsMatchTheModel(NoisyDomain(Maze(GoalConvention::kContinuing), {0.3, 0.0}));
}

TEST(NoisyDomain, TheModelIsTheFormulaOfItsHeader) {
  const NoisyDomain noisy(Maze(), {0.2, 0.1});
  const auto& maze = dynamic_cast<const GridWorld&>(noisy.base());
  const Mdp mdp = noisy.TrueMdp(0.9);
  const int n = noisy.num_states();
  // Bottom-left S (1, 1): up and right allowed, so slip sends "up" right with all of e.
  const StateId s = maze.StateAt(1, 1);
  const StateId up = maze.StateAt(1, 2);
  const StateId right = maze.StateAt(2, 1);
  const Eigen::MatrixXd p(mdp.transitions(GridWorld::kUp));
  EXPECT_NEAR(p(s, up), 0.9 * 0.8 + 0.1 / n, 1e-15);
  EXPECT_NEAR(p(s, right), 0.9 * 0.2 + 0.1 / n, 1e-15);
  EXPECT_NEAR(p(s, maze.StateAt(5, 4)), 0.1 / n, 1e-15);  // the goal, by teleport only
  EXPECT_NEAR(mdp.reward(s, GridWorld::kUp), 0.1 / n, 1e-15);
}

TEST(NoisyDomain, KeepsTheNoiseFreeDistancesAndRollsOutOnTheNoiseFreeMoves) {
  const NoisyDomain noisy(Maze(), {0.1, 0.01});
  const std::unique_ptr<Domain> clean = Maze();
  EXPECT_FALSE(noisy.deterministic());
  ASSERT_NE(noisy.noise_free(), nullptr);
  EXPECT_EQ(noisy.noise_free(), &noisy.base());
  EXPECT_EQ(clean->noise_free(), clean.get());
  EXPECT_EQ(ChainWalk().noise_free(), nullptr);
  const auto d = noisy.DistanceToGoal();
  const auto d0 = clean->DistanceToGoal();
  EXPECT_TRUE(std::equal(d.begin(), d.end(), d0.begin(), d0.end()));
  EXPECT_EQ(noisy.name(), "room@slip=0.1,teleport=0.01");
}

TEST(NoisyDomain, RefusesRandomBasesAndProbabilitiesOutsideTheUnitInterval) {
  EXPECT_THROW(NoisyDomain(std::make_unique<ChainWalk>(), {0.1, 0.0}), InvalidArgument);
  EXPECT_THROW(NoisyDomain(Maze(), {1.0, 0.0}), InvalidArgument);
  EXPECT_THROW(NoisyDomain(Maze(), {0.0, -0.1}), InvalidArgument);
}

TEST(NoisyDomain, TheSpecSuffixNamesTheNoiseAndResolvesWithIt) {
  const std::string maze = testing::MazePath("three_room");
  const std::unique_ptr<Domain> d =
      LoadDomain("maze:" + maze + "@teleport=0.01,slip=0.2", GoalConvention::kAbsorbing);
  const auto* noisy = dynamic_cast<const NoisyDomain*>(d.get());
  ASSERT_NE(noisy, nullptr);
  EXPECT_EQ(noisy->noise().slip, 0.2);
  EXPECT_EQ(noisy->noise().teleport, 0.01);
  EXPECT_EQ(ResolveDomainSpec("maze:" + maze + "@teleport=0.01,slip=0.2"),
            "maze:" + maze + "@slip=0.2,teleport=0.01");
  // Zero noise is the noise-free domain itself.
  EXPECT_EQ(dynamic_cast<const NoisyDomain*>(
                LoadDomain("maze:" + maze + "@slip=0", GoalConvention::kAbsorbing).get()),
            nullptr);
  for (const std::string suffix : {"@slip=1", "@slip=x", "@slip=0.1,slip=0.2", "@wind=0.1",
                                   "@slip=0.1,", "@slip=-0.5", "@slip=0.1,teleport=1e3"}) {
    EXPECT_THROW(LoadDomain("maze:" + maze + suffix, GoalConvention::kAbsorbing), InvalidArgument)
        << suffix;
  }
  EXPECT_THROW(LoadDomain("chain@slip=0.1", GoalConvention::kContinuing), InvalidArgument);
  EXPECT_THROW(LoadContinuousDomain("mountain-car@slip=0.1"), InvalidArgument);
}

TEST(NoisyObservations, ObservationsAreTheTrueStatePlusScaledGaussianNoise) {
  const std::unique_ptr<ContinuousDomain> loaded =
      LoadContinuousDomain("mountain-car@observation=0.02");
  const auto* noisy = dynamic_cast<const NoisyObservations*>(loaded.get());
  ASSERT_NE(noisy, nullptr);
  EXPECT_EQ(noisy->name(), "mountain-car@observation=0.02");
  EXPECT_THAT(noisy->settings(), ::testing::EndsWith(" observation=0.02"));
  const Eigen::VectorXd extent = noisy->upper() - noisy->lower();
  // A state well inside the box: no clipping, so observation - state is N(0, (0.02 extent)^2).
  const Eigen::Vector2d s(-0.5, 0.0);
  Rng rng(9);
  const int n = 20000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d squares = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d e = noisy->Observe(s, rng) - s;
    sum += e;
    squares += e.cwiseProduct(e);
  }
  for (int i = 0; i < 2; ++i) {
    const double sd = 0.02 * extent[i];
    EXPECT_NEAR(sum[i] / n, 0.0, 5 * sd / std::sqrt(n)) << i;
    EXPECT_NEAR(std::sqrt(squares[i] / n), sd, 5 * sd / std::sqrt(2.0 * n)) << i;
  }
  // Episodes: the reported next state is the state the next step reports, inside the box, and
  // the dynamics are the base's (the quadrature and the box unchanged).
  std::unique_ptr<ContinuousEpisode> episode = noisy->Reset(rng);
  for (int k = 0; k < 50; ++k) {
    const ContinuousTransition t = episode->Step(k % 3, rng);
    EXPECT_EQ(t.next, episode->state());
    EXPECT_TRUE((t.next.array() >= noisy->lower().array()).all());
    EXPECT_TRUE((t.next.array() <= noisy->upper().array()).all());
    if (t.terminal) break;
  }
  EXPECT_EQ(noisy->Outcomes(s, 1).size(), noisy->base().Outcomes(s, 1).size());
  for (const std::string spec : {"mountain-car@observation=2", "mountain-car@observation=x",
                                 "mountain-car@slip=0.1", "acrobot@observation=0.1,slip=0"}) {
    EXPECT_THROW(LoadContinuousDomain(spec), InvalidArgument) << spec;
  }
  EXPECT_EQ(ResolveDomainSpec("puddle-world@observation=0.05"), "puddle-world@observation=0.05");
  EXPECT_TRUE(IsContinuousDomainSpec("puddle-world@observation=0.05"));
  EXPECT_FALSE(IsContinuousDomainSpec("chain@slip=0.1"));
}

}  // namespace
}  // namespace ggk
