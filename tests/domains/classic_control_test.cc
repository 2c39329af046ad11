// The continuous testbeds (mountain car, puddle world, the inverted pendulum, acrobot): steps
// against values computed by hand from the published equations (Python, outside ggk), their
// noise against its quadrature, determinism per seed, and parameter files.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/acrobot.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/inverted_pendulum.h"
#include "ggk/domains/mountain_car.h"
#include "ggk/domains/pinball.h"
#include "ggk/domains/puddle_world.h"
#include "ggk/domains/wall_room.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

TEST(MountainCar, StepsMatchTheEquationsOfSuttonAndBarto) {
  const MountainCar car;
  Rng rng(1);
  // From (-0.5, 0) forward: v' = 0.001 - 0.0025 cos(-1.5), x' = -0.5 + v' (Python).
  const ContinuousTransition t = car.StepFrom(Eigen::Vector2d(-0.5, 0.0), 2, rng);
  EXPECT_NEAR(t.next[0], -0.49917684300416926, 1e-15);
  EXPECT_NEAR(t.next[1], 0.0008231569958307428, 1e-15);
  EXPECT_EQ(t.reward, -1.0);
  EXPECT_FALSE(t.terminal);
  // The left wall stops the car; the speed limit holds; the right hilltop ends the episode.
  const ContinuousTransition wall = car.StepFrom(Eigen::Vector2d(-1.19, -0.05), 0, rng);
  EXPECT_EQ(wall.next[0], -1.2);
  EXPECT_EQ(wall.next[1], 0.0);
  const ContinuousTransition fast = car.StepFrom(Eigen::Vector2d(-0.5, 0.0699), 2, rng);
  EXPECT_EQ(fast.next[1], 0.07);
  const ContinuousTransition goal = car.StepFrom(Eigen::Vector2d(0.45, 0.06), 2, rng);
  EXPECT_TRUE(goal.terminal);
  EXPECT_EQ(goal.next[0], 0.5);
  EXPECT_EQ(car.Outcomes(Eigen::Vector2d(-0.5, 0.0), 2).size(), 1u);
  EXPECT_EQ(car.lower(), Eigen::Vector2d(-1.2, -0.07));
  EXPECT_EQ(car.upper(), Eigen::Vector2d(0.5, 0.07));
}

TEST(PuddleWorld, RewardsAndNoiseFollowBoyanAndMoore) {
  const PuddleWorld world;
  // On the first puddle's axis: depth 0.1, reward -1 - 400 * 0.1; where both puddles meet, twice.
  EXPECT_NEAR(world.Reward(Eigen::Vector2d(0.3, 0.75)), -41.0, 1e-12);
  EXPECT_NEAR(world.Reward(Eigen::Vector2d(0.45, 0.75)), -81.0, 1e-12);
  // 0.05 beyond the first puddle's end: depth 0.05.
  EXPECT_NEAR(world.Reward(Eigen::Vector2d(0.05, 0.75)), -21.0, 1e-12);
  EXPECT_EQ(world.Reward(Eigen::Vector2d(0.9, 0.1)), -1.0);
  // The quadrature: weights sum to 1, the mean move is the noise-free one.
  const Eigen::Vector2d s(0.5, 0.2);
  double total = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const WeightedTransition& o : world.Outcomes(s, 0)) {
    total += o.weight;
    mean += o.weight * o.transition.next;
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_NEAR(mean[0], 0.5, 1e-15);
  EXPECT_NEAR(mean[1], 0.25, 1e-15);
  // Sampled steps: mean and standard deviation of the noise (5 standard errors).
  Rng rng(3);
  const int n = 20000;
  double sum = 0.0, squares = 0.0;
  for (int k = 0; k < n; ++k) {
    const double dx = world.StepFrom(s, 3, rng).next[0] - 0.55;
    sum += dx;
    squares += dx * dx;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(squares / n), 0.01, 5 * 0.01 / std::sqrt(2.0 * n));
  EXPECT_TRUE(world.IsTerminal(Eigen::Vector2d(0.95, 0.96)));
  EXPECT_FALSE(world.IsTerminal(Eigen::Vector2d(0.9, 0.9)));
}

TEST(WallRoom, TheThinWallBlocksEveryCrossingBelowTheDoorAndNoneAbove) {
  const WallRoom room;
  Rng rng(5);
  int blocked = 0;
  int through_door = 0;
  for (int k = 0; k < 20000; ++k) {
    // Starts within one step left of the wall, pushed right.
    const Eigen::Vector2d s(4.6 + 0.4 * rng.UniformDouble(), 10.0 * rng.UniformDouble());
    const ContinuousTransition t = room.StepFrom(s, 3, rng);
    const Eigen::Vector2d p = t.next;
    ASSERT_FALSE(room.Crosses(s, p)) << s.transpose() << " -> " << p.transpose();
    if (p == s) ++blocked;
    if (p[0] >= 5.0) {
      ++through_door;
      // Crossed the wall's line, so above its top (the straight way's height there).
      const double f = (5.0 - s[0]) / (p[0] - s[0]);
      EXPECT_GE(s[1] + f * (p[1] - s[1]), 7.0);
    }
  }
  EXPECT_GT(blocked, 1000);
  EXPECT_GT(through_door, 1000);
  // The quadrature: weights sum to 1, the mean move is the noise-free one in open space.
  const Eigen::Vector2d open(2.0, 8.0);
  double total = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const WeightedTransition& o : room.Outcomes(open, 0)) {
    total += o.weight;
    mean += o.weight * o.transition.next;
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_NEAR(mean[0], 2.0, 1e-12);
  EXPECT_NEAR(mean[1], 8.5, 1e-12);
  // The goal disc ends the episode with reward 1; nothing else is rewarded.
  EXPECT_TRUE(room.IsTerminal(Eigen::Vector2d(9.5, 1.5)));
  EXPECT_FALSE(room.IsTerminal(Eigen::Vector2d(7.0, 1.0)));
  const ContinuousTransition in = room.StepFrom(Eigen::Vector2d(8.0, 1.0), 3, rng);
  EXPECT_EQ(in.reward, in.terminal ? 1.0 : 0.0);
  WallRoomOptions bad;
  bad.wall_x = 10.0;
  EXPECT_THROW(WallRoom{bad}, InvalidArgument);
}

TEST(InvertedPendulum, AccelerationAndStepsFollowLagoudakisAndParr) {
  const InvertedPendulum pendulum;
  // theta 0.1, theta_dot 0.3, u = +50 N (Python, the equation of the header).
  EXPECT_NEAR(pendulum.Acceleration(0.1, 0.3, 50.0), -7.042109449786329, 1e-12);
  EXPECT_EQ(pendulum.Acceleration(0.0, 0.0, 0.0), 0.0);
  // Euler step of 0.1 s; the three-point rule over the +-10 N noise has the noise-free mean of
  // the next angle (linear in u) and weights summing to 1.
  const Eigen::Vector2d s(0.1, 0.3);
  double total = 0.0, mean_rate = 0.0;
  for (const WeightedTransition& o : pendulum.Outcomes(s, 2)) {
    total += o.weight;
    mean_rate += o.weight * o.transition.next[1];
    EXPECT_NEAR(o.transition.next[0], 0.13, 1e-15);
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_NEAR(mean_rate, 0.3 + 0.1 * -7.042109449786329, 1e-12);
  // Past pi/2 the pendulum has fallen: -1, failed, terminal.
  Rng rng(5);
  const ContinuousTransition fall =
      pendulum.StepFrom(Eigen::Vector2d(std::numbers::pi / 2 - 0.01, 1.0), 1, rng);
  EXPECT_TRUE(fall.terminal);
  EXPECT_TRUE(fall.failed);
  EXPECT_EQ(fall.reward, -1.0);
  EXPECT_EQ(pendulum.test_protocol()->score, ContinuousTestScore::kStepsBeforeFailure);
  EXPECT_EQ(pendulum.test_protocol()->steps, 3000);
}

TEST(Acrobot, DerivativeAndRungeKuttaStepMatchGymnasiumsEquations) {
  // Gymnasium's Acrobot-v1 ("nips" dynamics) at (0.3, -0.2, 0.5, -1.0), torque +1 (Python).
  const Eigen::Vector4d s(0.3, -0.2, 0.5, -1.0);
  const Eigen::Vector4d d = Acrobot::Derivative(s, 1.0);
  EXPECT_NEAR(d[0], 0.5, 1e-15);
  EXPECT_NEAR(d[1], -1.0, 1e-15);
  EXPECT_NEAR(d[2], -2.6942111122581287, 1e-12);
  EXPECT_NEAR(d[3], 4.159066624911629, 1e-12);
  const Acrobot acrobot;
  Rng rng(1);
  const ContinuousTransition t = acrobot.StepFrom(s, 2, rng);
  EXPECT_NEAR(t.next[0], 0.34240223980690004, 1e-12);
  EXPECT_NEAR(t.next[1], -0.3097298841470114, 1e-12);
  EXPECT_NEAR(t.next[2], -0.08615535585922807, 1e-12);
  EXPECT_NEAR(t.next[3], -0.07575272912630138, 1e-12);
  EXPECT_FALSE(t.terminal);
  // Straight up is terminal, hanging down is not.
  EXPECT_TRUE(acrobot.IsTerminal(Eigen::Vector4d(std::numbers::pi, 0.0, 0.0, 0.0)));
  EXPECT_FALSE(acrobot.IsTerminal(Eigen::Vector4d::Zero()));
  EXPECT_TRUE(acrobot.periodic(0));
  EXPECT_FALSE(acrobot.periodic(2));
}

TEST(ClassicDomains, SamplesAreDeterminedByTheSeed) {
  const std::string pinball = "pinball:" + testing::SourcePath("data/classic/pinball-simple.cfg");
  for (const std::string& spec :
       {std::string("mountain-car"), std::string("puddle-world"), std::string("inverted-pendulum"),
        std::string("acrobot"), pinball}) {
    const auto domain = LoadContinuousDomain(spec);
    RandomWalkSampler::Options options;
    options.num_walks = 3;
    options.walk_length = 200;
    const RandomWalkSampler sampler(options);
    Rng a = Rng::ForStream(11, 0, StreamPurpose::kSampling);
    Rng b = Rng::ForStream(11, 0, StreamPurpose::kSampling);
    Rng c = Rng::ForStream(12, 0, StreamPurpose::kSampling);
    const ContinuousSampleSet first = sampler.Sample(*domain, a);
    const ContinuousSampleSet second = sampler.Sample(*domain, b);
    const ContinuousSampleSet other = sampler.Sample(*domain, c);
    ASSERT_EQ(first.size(), 600u) << spec;
    bool differs = false;
    for (std::size_t i = 0; i < first.size(); ++i) {
      ASSERT_EQ(first.state(i), second.state(i)) << spec << " sample " << i;
      ASSERT_EQ(first.action(i), second.action(i)) << spec;
      ASSERT_EQ(first.reward(i), second.reward(i)) << spec;
      differs = differs || first.state(i) != other.state(i);
    }
    EXPECT_TRUE(differs) << spec;
  }
}

TEST(ClassicDomains, EvaluationStatesAreFixedInsideTheBoxAndNotTerminal) {
  const MountainCar car;
  const std::vector<Eigen::VectorXd> states = car.EvaluationStates(500);
  ASSERT_EQ(states.size(), 500u);
  for (const Eigen::VectorXd& s : states) {
    EXPECT_FALSE(car.IsTerminal(s));
    EXPECT_TRUE((s.array() >= car.lower().array()).all() &&
                (s.array() <= car.upper().array()).all());
  }
  EXPECT_EQ(car.EvaluationStates(500), states);
}

TEST(ClassicDomains, ParameterFilesSetTheDomainAndBadOnesAreRefused) {
  const testing::TemporaryFolder folder;
  const std::string path = folder.Write("car.json", "{\"force\": 0.0015, \"test_steps\": 500}");
  const auto domain = LoadContinuousDomain("mountain-car:" + path);
  const auto& car = dynamic_cast<const MountainCar&>(*domain);
  EXPECT_EQ(car.options().force, 0.0015);
  EXPECT_EQ(car.test_protocol()->steps, 500);
  EXPECT_NE(car.settings().find("force=0.0015"), std::string::npos);
  const auto refused = [&](const std::string& spec, const std::string& expected) {
    try {
      LoadContinuousDomain(spec);
      ADD_FAILURE() << "accepted: " << spec;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("mountain-car:" + folder.Write("a.json", "{\n \"forse\": 1}"), "a.json:2:11");
  refused("puddle-world:" + folder.Write("b.json", "{\"noise\": -1}"), "b.json:1:11");
  refused("inverted-pendulum:" + folder.Write("c.json", "{\"test_steps\": 1.5}"), "integer");
  refused("mountain-car:" + folder.Write("d.json", "{\"start_low\": 0.6}"), "start range");
  refused("acrobot:" + folder.File("missing.json"), "missing.json");
  refused("mountain-car:", "names no file");
  refused("mountain-cart", "not understood");
}

}  // namespace
}  // namespace ggk

namespace ggk {
namespace {

TEST(Pinball, StepsFollowRlpysModel) {
  const Pinball pinball = Pinball::FromFile(testing::SourcePath("data/classic/pinball-simple.cfg"));
  Rng rng(1);
  // At rest in open space, "xdot+": v = (0.2, 0), 20 sub-steps of 0.2 * 0.02 / 20, then the drag.
  const ContinuousTransition push = pinball.StepFrom(Eigen::Vector4d(0.5, 0.9, 0.0, 0.0), 0, rng);
  EXPECT_NEAR(push.next[0], 0.504, 1e-12);
  EXPECT_NEAR(push.next[1], 0.9, 1e-15);
  EXPECT_NEAR(push.next[2], 0.2 * 0.995, 1e-15);
  EXPECT_EQ(push.reward, -5.0);
  const ContinuousTransition coast = pinball.StepFrom(Eigen::Vector4d(0.5, 0.9, 0.0, 0.0), 4, rng);
  EXPECT_EQ(coast.reward, -1.0);
  // Towards the left wall (its edge at x = 0.01): the ball bounces back at the same speed.
  const ContinuousTransition bounce =
      pinball.StepFrom(Eigen::Vector4d(0.035, 0.5, -1.0, 0.0), 4, rng);
  EXPECT_GT(bounce.next[2], 0.0);
  EXPECT_NEAR(Eigen::Vector2d(bounce.next[2], bounce.next[3]).norm(), 0.995, 1e-12);
  // Next to the target, moving in: +10000 and the episode ends.
  const ContinuousTransition goal = pinball.StepFrom(Eigen::Vector4d(0.9, 0.25, 0.0, -1.0), 4, rng);
  EXPECT_TRUE(goal.terminal);
  EXPECT_EQ(goal.reward, 10000.0);
  // Without thrust the speed never grows: reflections keep it, the drag shrinks it.
  for (int k = 0; k < 2000; ++k) {
    Eigen::Vector4d s(0.03 + 0.94 * rng.UniformDouble(), 0.03 + 0.94 * rng.UniformDouble(),
                      2.0 * rng.UniformDouble() - 1.0, 2.0 * rng.UniformDouble() - 1.0);
    if (pinball.IsTerminal(s)) continue;
    const ContinuousTransition t = pinball.StepFrom(s, 4, rng);
    EXPECT_LE(Eigen::Vector2d(t.next[2], t.next[3]).norm(),
              Eigen::Vector2d(s[2], s[3]).norm() + 1e-12);
  }
}

TEST(Pinball, ConfigurationsAreRefusedWithTheirPosition) {
  const testing::TemporaryFolder folder;
  const auto refused = [&](const std::string& text, const std::string& expected) {
    try {
      Pinball::FromFile(folder.Write("p.cfg", text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  const std::string head = "ball 0.02\ntarget 0.9 0.2 0.04\n";
  refused(head + "start 0.2 0.9\nwall 0 0 1 1\n", "p.cfg:4:1");
  refused(head + "start 0.2 0.9\npolygon 0 0 1 0\n", "at least three corners");
  refused(head + "start 0.2 1.5\n", "p.cfg:3:11");
  refused(head + "start 0.2 0.9\npolygon 0.1 0.8 0.3 0.8 0.3 nan\n", "not a finite number");
  refused(head + "start 0.2 0.9\npolygon 0.1 0.8 0.3 0.8 0.2 0.95\n", "inside an obstacle");
  refused(head + "start 0.2 0.9\npolygon 0.1 0.8 0.3 0.8 0.2 0.89\n", "touches an obstacle");
  refused("ball 0.02\nstart 0.2 0.9\n", "needs a 'ball', a 'target' and a 'start'");
}

}  // namespace
}  // namespace ggk
