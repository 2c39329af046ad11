#include "ggk/domains/khepera_domain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

KheperaDomain EmptyBox(KheperaOptions options) {
  return KheperaDomain(KheperaArena("box", 400, 400, {}), options);
}

TEST(KheperaDomain, CalibrationIsInterpolatedAndZeroOutOfRange) {
  // REFERENCE section 7: 1023@8, 1000@10, 450@20, 275@30, ..., 80@100, 0 beyond.
  EXPECT_EQ(KheperaDomain::SensorValue(0.0), 1023.0);
  EXPECT_EQ(KheperaDomain::SensorValue(8.0), 1023.0);
  EXPECT_EQ(KheperaDomain::SensorValue(10.0), 1000.0);
  EXPECT_EQ(KheperaDomain::SensorValue(20.0), 450.0);
  EXPECT_DOUBLE_EQ(KheperaDomain::SensorValue(25.0), (450.0 + 275.0) / 2);
  EXPECT_DOUBLE_EQ(KheperaDomain::SensorValue(95.0), 85.0);
  EXPECT_EQ(KheperaDomain::SensorValue(100.0), 80.0);
  EXPECT_EQ(KheperaDomain::SensorValue(100.5), 0.0);
  EXPECT_EQ(KheperaDomain::SensorValue(INFINITY), 0.0);
}

TEST(KheperaDomain, SensorReadingsMatchHandComputedDistancesToAWall) {
  KheperaOptions options;
  options.rays_per_sensor = 1;  // one ray along each sensor's axis: a closed-form distance
  const KheperaDomain domain = EmptyBox(options);
  // Facing the wall x = 400; the front sensors sit 24.5 mm ahead of the centre.
  const KheperaPose pose{355.5, 200.0, 0.0};
  const Eigen::VectorXd s = domain.Sense(pose, nullptr);
  EXPECT_EQ(s[2], 450.0);  // s3, front-left: 400 - 355.5 - 24.5 = 20 mm
  EXPECT_EQ(s[3], 450.0);  // s4, front-right
  // s2 at (18, 17.5) looking 45 degrees left: reaches x = 400 after (400 - 373.5) / cos 45.
  const double d2 = (400.0 - (355.5 + 18.0)) / std::cos(kPi / 4);
  ASSERT_GT(d2, 30.0);
  ASSERT_LT(d2, 40.0);
  EXPECT_EQ(s[1], std::round(275.0 + (190.0 - 275.0) * (d2 - 30.0) / 10.0));
  EXPECT_EQ(s[4], s[1]);  // s5 mirrors s2 (the wall is perpendicular to the heading)
  // Side and back sensors see walls 177 mm and more away: exactly 0.
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(s[5], 0.0);
  EXPECT_EQ(s[6], 0.0);
  EXPECT_EQ(s[7], 0.0);
  // Facing +y the wall is on the right: s6 at (9.5, -23) looking -90 degrees sits at
  // x = 355.5 + 23 and looks along +x, 21.5 mm from the wall.
  const Eigen::VectorXd turned = domain.Sense({355.5, 200.0, kPi / 2}, nullptr);
  const double d6 = 400.0 - (355.5 + 23.0);
  EXPECT_EQ(turned[5], std::round(450.0 + (275.0 - 450.0) * (d6 - 20.0) / 10.0));
  EXPECT_EQ(turned[2], 0.0);
}

TEST(KheperaDomain, NoiseIsMultiplicativeAndBoundedAndZeroStaysZero) {
  const KheperaDomain domain = EmptyBox(KheperaOptions());
  const KheperaPose pose{355.5, 200.0, 0.0};
  const Eigen::VectorXd clean = domain.Sense(pose, nullptr);
  Rng rng(3);
  bool varied = false;
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd noisy = domain.Sense(pose, &rng);
    for (int k = 0; k < 8; ++k) {
      if (clean[k] == 0.0) {
        EXPECT_EQ(noisy[k], 0.0);
      } else {
        EXPECT_LE(std::abs(noisy[k] - clean[k]), 0.1 * clean[k] + 1.0);
        varied = varied || noisy[k] != clean[k];
      }
    }
  }
  EXPECT_TRUE(varied);
}

TEST(KheperaDomain, MovesWithoutSlipFollowTheKinematics) {
  KheperaOptions options;
  options.wheel_slip = 0.0;
  const KheperaDomain domain = EmptyBox(options);
  bool collided = true;
  // Forward: 10 pulses / 10 ms = 80 mm/s for 200 ms = 16 mm.
  const KheperaPose forward = domain.Move({100, 100, kPi / 6}, 0, nullptr, &collided);
  EXPECT_FALSE(collided);
  EXPECT_NEAR(forward.x, 100 + 16 * std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR(forward.y, 100 + 16 * std::sin(kPi / 6), 1e-9);
  EXPECT_NEAR(forward.heading, kPi / 6, 1e-12);
  // Left rotation: wheels -40 and +40 mm/s on a 53 mm base turn 80 / 53 rad/s in place.
  const KheperaPose left = domain.Move({100, 100, 0}, 1, nullptr, &collided);
  EXPECT_NEAR(left.heading, 80.0 / 53.0 * 0.2, 1e-12);
  EXPECT_NEAR(left.x, 100, 1e-9);
  EXPECT_NEAR(left.y, 100, 1e-9);
  const KheperaPose right = domain.Move({100, 100, 0}, 2, nullptr, &collided);
  EXPECT_NEAR(right.heading, -80.0 / 53.0 * 0.2, 1e-12);
  const KheperaPose back = domain.Move({100, 100, 0}, 3, nullptr, &collided);
  EXPECT_NEAR(back.x, 84, 1e-9);
}

TEST(KheperaDomain, ACollidingMoveStopsBeforeTheWallAndCostsTwo) {
  KheperaOptions options;
  options.wheel_slip = 0.0;
  const KheperaDomain domain = EmptyBox(options);
  // 10 mm of room before the robot's rim touches x = 400; a forward move wants 16 mm.
  const double start = 400.0 - 27.5 - 10.0;
  Rng rng(1);
  std::unique_ptr<ContinuousEpisode> episode = domain.EpisodeAt({start, 200, 0}, rng);
  const ContinuousTransition t = episode->Step(0, rng);
  EXPECT_TRUE(t.failed);
  EXPECT_EQ(t.reward, -2.0);
  const double x = episode->Describe()[0];
  // Stopped at the last free check: 6 of 10 substeps of 1.6 mm.
  EXPECT_NEAR(x, start + 9.6, 1e-9);
  EXPECT_LE(x, 400.0 - 27.5);
  // Moving away is free and earns nothing; forward into open space earns +1.
  const ContinuousTransition away = episode->Step(3, rng);
  EXPECT_FALSE(away.failed);
  EXPECT_EQ(away.reward, 0.0);
  std::unique_ptr<ContinuousEpisode> open = domain.EpisodeAt({200, 200, 0}, rng);
  EXPECT_EQ(open->Step(0, rng).reward, 1.0);
}

TEST(KheperaDomain, SlipVariesMovesWithinItsBoundAndIsSeeded) {
  const KheperaDomain domain = EmptyBox(KheperaOptions());
  Rng rng(11);
  double sum = 0.0;
  double lo = INFINITY;
  double hi = 0.0;
  for (int i = 0; i < 2000; ++i) {
    bool collided = false;
    const KheperaPose p = domain.Move({200, 200, 0}, 0, &rng, &collided);
    const double distance = std::hypot(p.x - 200, p.y - 200);
    sum += distance;
    lo = std::min(lo, distance);
    hi = std::max(hi, distance);
    // Each wheel within +-10%: the straight-line distance within +-10% of 16 mm.
    EXPECT_GE(distance, 16 * 0.9 - 1e-9);
    EXPECT_LE(distance, 16 * 1.1 + 1e-9);
  }
  EXPECT_NEAR(sum / 2000, 16.0, 0.1);
  EXPECT_LT(lo, 15.0);
  EXPECT_GT(hi, 17.0);
  // One seed, one run.
  RandomWalkSampler::Options walks;
  walks.num_walks = 3;
  walks.walk_length = 50;
  Rng a(5);
  Rng b(5);
  EXPECT_EQ(RandomWalkSampler(walks).Sample(domain, a), RandomWalkSampler(walks).Sample(domain, b));
}

TEST(KheperaDomain, RandomWalksMostlySeeAZeroSensorAndCollideSometimes) {
  const KheperaDomain domain =
      KheperaDomain::FromFile(testing::SourcePath("data/khepera/training.json"), KheperaOptions());
  RandomWalkSampler::Options walks;
  walks.num_walks = 20;
  walks.walk_length = 100;
  Rng rng(2);
  const ContinuousSampleSet samples = RandomWalkSampler(walks).Sample(domain, rng);
  ASSERT_EQ(samples.size(), 2000u);
  int collisions = 0;
  int surrounded = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    // The paper relies on some sensor reading 0 (the robot is rarely surrounded); in the
    // reconstructed arena only the narrow gaps between blocks see all eight sensors lit.
    surrounded += samples.next_state(i).minCoeff() > 0.0 ? 1 : 0;
    EXPECT_GE(samples.next_state(i).minCoeff(), 0.0);
    EXPECT_LE(samples.next_state(i).maxCoeff(), 1023.0);
    collisions += samples.reward(i) == -2.0 ? 1 : 0;
  }
  EXPECT_LT(surrounded, 0.05 * samples.size());
  EXPECT_GT(collisions, 0);
}

TEST(KheperaArena, FileErrorsNameTheField) {
  testing::TemporaryFolder folder;
  const auto error = [&](const std::string& text) -> std::string {
    try {
      KheperaArena::FromFile(folder.Write("a.json", text), 27.5);
    } catch (const ParseError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error(R"({"name": "x", "size": [100, 400]})"), HasSubstr("field 'size'"));
  EXPECT_THAT(error(R"({"name": "x", "size": [400, 400], "obstacles": [{"type": "disc"}]})"),
              HasSubstr("not an obstacle type"));
  EXPECT_THAT(
      error(
          R"({"name": "x", "size": [400, 400], "obstacles": [{"type": "box", "min": [10, 10], "max": [500, 20]}]})"),
      HasSubstr("obstacles[0].max[0]"));
  EXPECT_THAT(
      error(R"({"name": "x", "size": [400, 400], "start": {"x": 10, "y": 200, "heading_deg": 0}})"),
      HasSubstr("is not free"));
  EXPECT_THAT(error(R"({"name": "x", "size": [400, 400], "wals": []})"), HasSubstr("wals"));
  EXPECT_EQ(
      error(
          R"({"name": "x", "size": [400, 400], "start": {"x": 100, "y": 200, "heading_deg": 0}})"),
      "no error");
}

}  // namespace
}  // namespace ggk
