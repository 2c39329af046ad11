// The two-joint arm (paper section 6.1): kinematics, collision tests, the state set against a
// brute-force check, disallowed actions, the true model against value iteration, file errors.

#include "ggk/domains/arm_domain.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>
#include <set>

#include "ggk/core/error.h"
#include "ggk/solvers/exact_solver.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

constexpr double kTol = 1e-12;

TEST(ArmGeometry, ForwardKinematicsMatchesHandComputedPoses) {
  ArmGeometry g;
  g.link1 = 1.0;
  g.link2 = 0.5;
  g.base = {2.0, -1.0};
  ArmPose p = g.Pose(0.0, 0.0);  // straight along x
  EXPECT_NEAR(p.elbow.x(), 3.0, kTol);
  EXPECT_NEAR(p.elbow.y(), -1.0, kTol);
  EXPECT_NEAR(p.hand.x(), 3.5, kTol);
  EXPECT_NEAR(p.hand.y(), -1.0, kTol);
  p = g.Pose(90.0, -90.0);  // up, then right
  EXPECT_NEAR(p.elbow.x(), 2.0, kTol);
  EXPECT_NEAR(p.elbow.y(), 0.0, kTol);
  EXPECT_NEAR(p.hand.x(), 2.5, kTol);
  EXPECT_NEAR(p.hand.y(), 0.0, kTol);
  p = g.Pose(30.0, 150.0);  // folded back: second link points along -x
  EXPECT_NEAR(p.elbow.x(), 2.0 + std::sqrt(3.0) / 2.0, kTol);
  EXPECT_NEAR(p.elbow.y(), -0.5, kTol);
  EXPECT_NEAR(p.hand.x(), 2.0 + std::sqrt(3.0) / 2.0 - 0.5, kTol);
  EXPECT_NEAR(p.hand.y(), -0.5, kTol);
}

TEST(ArmGeometry, SegmentDistancesMatchHandComputedCases) {
  const Eigen::Vector2d o(0, 0), x(2, 0);
  EXPECT_NEAR(PointSegmentDistance({1, 1}, o, x), 1.0, kTol);            // above the middle
  EXPECT_NEAR(PointSegmentDistance({3, 0}, o, x), 1.0, kTol);            // beyond the end
  EXPECT_NEAR(PointSegmentDistance({-3, 4}, o, x), 5.0, kTol);           // before the start
  EXPECT_EQ(SegmentSegmentDistance(o, x, {1, -1}, {1, 1}), 0.0);         // crossing
  EXPECT_NEAR(SegmentSegmentDistance(o, x, {0, 2}, {2, 2}), 2.0, kTol);  // parallel
  EXPECT_NEAR(SegmentSegmentDistance(o, x, {3, 1}, {4, 5}), std::sqrt(2.0), kTol);
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(PolygonContains(square, {0.5, 0.5}));
  EXPECT_TRUE(PolygonContains(square, {1.0, 0.5}));  // boundary counts
  EXPECT_FALSE(PolygonContains(square, {1.5, 0.5}));
  ArmObstacle box;
  box.shape = ArmObstacle::Shape::kPolygon;
  box.points = square;
  EXPECT_EQ(SegmentObstacleDistance({-1, 0.5}, {2, 0.5}, box), 0.0);     // passes through
  EXPECT_EQ(SegmentObstacleDistance({0.2, 0.2}, {0.3, 0.3}, box), 0.0);  // inside
  EXPECT_NEAR(SegmentObstacleDistance({2, 0}, {2, 1}, box), 1.0, kTol);
  ArmObstacle disc;
  disc.center = {0, 2};
  disc.radius = 0.5;
  EXPECT_NEAR(SegmentObstacleDistance({-1, 0}, {1, 0}, disc), 1.5, kTol);
  EXPECT_EQ(SegmentObstacleDistance({-1, 2}, {1, 2}, disc), 0.0);
}

// A small arm: 30-degree grid, a disc and a triangle.
std::string SmallArm(bool check_sweep = true) {
  return fmt::format(R"({{
    "links": [1, 0.8], "base": [0, 0], "link_thickness": 0.05,
    "theta1": {{"min": 0, "max": 180}}, "theta2": {{"min": -150, "max": 150}}, "step_deg": 30,
    "check_sweep": {},
    "obstacles": [{{"type": "disc", "center": [0.2, 1.3], "radius": 0.3}},
                  {{"type": "polygon", "points": [[1.2, 0.1], [1.7, 0.1], [1.45, 0.6]]}}],
    "object": {{"center": [-1.2, 0.5], "radius": 0.35}},
    "path_examples": {{"A": [0, 0]}}
  }})",
                     check_sweep ? "true" : "false");
}

// Brute force: a pose collides when any of 801 points along a link lies within the obstacle
// (disc: distance to the center; triangle: barycentric signs) widened by half the thickness.
bool BruteCollides(double t1, double t2) {
  const double r1 = t1 * std::numbers::pi / 180, r12 = (t1 + t2) * std::numbers::pi / 180;
  const Eigen::Vector2d elbow(std::cos(r1), std::sin(r1));
  const Eigen::Vector2d hand = elbow + 0.8 * Eigen::Vector2d(std::cos(r12), std::sin(r12));
  const Eigen::Vector2d a(1.2, 0.1), b(1.7, 0.1), c(1.45, 0.6);
  const auto in_triangle = [&](const Eigen::Vector2d& p) {
    const auto side = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v,
                         const Eigen::Vector2d& q) {
      return (v.x() - u.x()) * (q.y() - u.y()) - (v.y() - u.y()) * (q.x() - u.x());
    };
    return side(a, b, p) >= 0 && side(b, c, p) >= 0 && side(c, a, p) >= 0;
  };
  const double half = 0.025;
  for (int link = 0; link < 2; ++link) {
    const Eigen::Vector2d from = link == 0 ? Eigen::Vector2d(0, 0) : elbow;
    const Eigen::Vector2d to = link == 0 ? elbow : hand;
    for (int i = 0; i <= 800; ++i) {
      const Eigen::Vector2d p = from + (to - from) * (i / 800.0);
      if ((p - Eigen::Vector2d(0.2, 1.3)).norm() <= 0.3 + half) return true;
      if (in_triangle(p)) return true;
      // Thickness near the triangle: distance to its edges by dense sampling too (only near it).
      if (p.x() < 1.2 - half || p.x() > 1.7 + half || p.y() < 0.1 - half || p.y() > 0.6 + half)
        continue;
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector2d u = e == 0 ? a : e == 1 ? b : c;
        const Eigen::Vector2d v = e == 0 ? b : e == 1 ? c : a;
        for (int k = 0; k <= 200; ++k) {
          if ((p - (u + (v - u) * (k / 200.0))).norm() <= half) return true;
        }
      }
    }
  }
  return false;
}

TEST(ArmDomain, StateSetEqualsABruteForceCollisionCheck) {
  const ArmDomain arm = ArmDomain::FromString(SmallArm(), "small.json", {});
  ASSERT_EQ(arm.theta1().count, 7);
  ASSERT_EQ(arm.theta2().count, 11);
  int free = 0;
  for (int i1 = 0; i1 < 7; ++i1) {
    for (int i2 = 0; i2 < 11; ++i2) {
      const double t1 = 30.0 * i1, t2 = -150.0 + 30.0 * i2;
      const bool collides = BruteCollides(t1, t2);
      const StateId s = arm.StateAt(t1, t2);
      EXPECT_EQ(s < 0, collides) << t1 << ", " << t2;
      if (s < 0) continue;
      ++free;
      const Eigen::VectorXd c = arm.Coordinates(s);
      EXPECT_EQ(c[0], t1);
      EXPECT_EQ(c[1], t2);
      const Eigen::Vector2d hand = arm.geometry().Pose(t1, t2).hand;
      EXPECT_EQ(arm.IsGoal(s), (hand - Eigen::Vector2d(-1.2, 0.5)).norm() <= 0.35);
    }
  }
  EXPECT_EQ(arm.num_states(), free);
  EXPECT_GT(arm.num_colliding(), 0);
  EXPECT_GT(free, 20);
  EXPECT_FALSE(arm.goals().empty());
}

TEST(ArmDomain, ActionsAreDisallowedOffTheRangeAndIntoCollisions) {
  const ArmDomain arm = ArmDomain::FromString(SmallArm(), "small.json", {});
  for (StateId s = 0; s < arm.num_states(); ++s) {
    const Eigen::VectorXd c = arm.Coordinates(s);
    for (ActionId a = 0; a < 4; ++a) {
      const double t1 = c[0] + (a == 0 ? 30 : a == 1 ? -30 : 0);
      const double t2 = c[1] + (a == 2 ? 30 : a == 3 ? -30 : 0);
      const bool in_range = t1 >= 0 && t1 <= 180 && t2 >= -150 && t2 <= 150;
      const StateId next = arm.Successor(s, a);
      if (!in_range || BruteCollides(t1, t2)) {
        EXPECT_EQ(next, -1) << s << " " << a;
        continue;
      }
      // Otherwise allowed unless the sweep hits something at 1-degree steps.
      bool swept = false;
      for (int k = 1; k < 30; ++k) {
        swept =
            swept || BruteCollides(c[0] + (t1 - c[0]) * k / 30.0, c[1] + (t2 - c[1]) * k / 30.0);
      }
      EXPECT_EQ(next < 0, swept) << s << " " << a;
      if (next >= 0) {
        EXPECT_EQ(next, arm.StateAt(t1, t2));
      }
    }
    EXPECT_EQ(arm.IsAllowed(s, 0), !arm.IsGoal(s) && arm.Successor(s, 0) >= 0);
  }
}

TEST(ArmDomain, SweepCheckBlocksAMoveThroughAThinObstacle) {
  // A small disc on link 1's path at 15 degrees: both ends of the 30-degree move are free.
  const std::string text = R"({"links": [1, 1], "base": [0, 0],
    "theta1": {"min": 0, "max": 30}, "theta2": {"min": 0, "max": 30}, "step_deg": 30,
    "check_sweep": CHECK,
    "obstacles": [{"type": "disc", "center": [0.4829629131445341, 0.12940952255126037],
                   "radius": 0.05}],
    "object": {"center": [1.7320508075688772, 1], "radius": 0.01}})";
  const auto load = [&](const char* check) {
    std::string t = text;
    t.replace(t.find("CHECK"), 5, check);
    return ArmDomain::FromString(t, "thin.json", {});
  };
  const ArmDomain checked = load("true");
  const ArmDomain unchecked = load("false");
  ASSERT_EQ(checked.num_states(), 4);
  const StateId s = checked.StateAt(0, 0);
  EXPECT_EQ(checked.Successor(s, ArmDomain::kShoulderPlus), -1);
  EXPECT_EQ(unchecked.Successor(unchecked.StateAt(0, 0), ArmDomain::kShoulderPlus),
            unchecked.StateAt(30, 0));
  // Elbow moves do not pass the obstacle.
  EXPECT_EQ(checked.Successor(s, ArmDomain::kElbowPlus), checked.StateAt(0, 30));
}

// V* of the arm's true model by value iteration against the closed form gamma^(d - 1), with d
// from a breadth-first search over Step() written here.
TEST(ArmDomain, TrueModelMatchesValueIterationAndTheClosedForm) {
  for (GoalConvention convention : {GoalConvention::kAbsorbing, GoalConvention::kContinuing}) {
    ArmDomain::Options options;
    options.goal_convention = convention;
    const ArmDomain arm = ArmDomain::FromFile(testing::SourcePath("data/arm/paper.json"), options);
    EXPECT_EQ(arm.num_states(), 1606);
    EXPECT_EQ(arm.goals().size(), 16u);
    const int n = arm.num_states();
    std::vector<int> d(n, -1);
    std::deque<StateId> queue;
    for (StateId g : arm.goals()) {
      d[g] = 0;
      queue.push_back(g);
    }
    // Moves are reversible (same sweep both ways), so distances to goals are distances from them.
    Rng rng(0);
    while (!queue.empty()) {
      const StateId u = queue.front();
      queue.pop_front();
      for (ActionId a = 0; a < 4; ++a) {
        const StateId v = arm.Successor(u, a);
        if (v < 0) continue;
        EXPECT_EQ(arm.Successor(v, a ^ 1), u) << "move " << a << " from " << u << " reverses";
        if (d[v] < 0) {
          d[v] = d[u] + 1;
          queue.push_back(v);
        }
      }
    }
    const auto distance = arm.DistanceToGoal();
    for (StateId s = 0; s < n; ++s) ASSERT_EQ(distance[s], d[s]) << s;
    const ExactSolution exact = SolveExactly(arm.TrueMdp(0.9), ExactSolverOptions());
    const bool absorbing = convention == GoalConvention::kAbsorbing;
    for (StateId s = 0; s < n; ++s) {
      if (arm.IsGoal(s)) {
        if (absorbing) {
          EXPECT_EQ(exact.v[s], 0.0);
        }
        continue;
      }
      ASSERT_GT(d[s], 0);
      if (absorbing) {
        EXPECT_NEAR(exact.v[s], std::pow(0.9, d[s] - 1), 1e-9) << s;
      } else {
        EXPECT_GT(exact.v[s], std::pow(0.9, d[s] - 1) - 1e-9) << s;  // later goals add value
      }
      const Transition t = arm.Step(s, exact.policy[s], rng);
      EXPECT_EQ(d[t.next], d[s] - 1) << "the optimal move from " << s << " approaches a goal";
    }
  }
}

TEST(ArmDomain, TestProtocolAndPathExamples) {
  const ArmDomain arm =
      ArmDomain::FromFile(testing::SourcePath("data/arm/paper.json"), ArmDomain::Options());
  const TestProtocol* test = arm.test_protocol();
  ASSERT_NE(test, nullptr);
  EXPECT_EQ(test->kind, "random-non-goal");
  EXPECT_EQ(test->starts.size(), 1606u - 16u);
  int largest = 0;
  for (int d : arm.DistanceToGoal()) largest = std::max(largest, d);
  EXPECT_EQ(test->step_cap, 2 * largest);
  ASSERT_EQ(arm.path_examples().size(), 2u);
  EXPECT_EQ(arm.path_examples()[0].first, "A");
  EXPECT_EQ(arm.path_examples()[0].second, arm.StateAt(30, 0));
  EXPECT_TRUE(arm.IsGoal(arm.path_examples()[1].second));
  EXPECT_EQ(arm.CoordinateHeader(), "theta1,theta2");
  EXPECT_EQ(arm.coordinate_unit(), 5.0);
  EXPECT_EQ(arm.DescriptionNames().size(), arm.Describe(0).size());
}

void ExpectError(const std::string& text, const std::string& what) {
  EXPECT_THAT([&] { ArmDomain::FromString(text, "bad.json", {}); },
              ::testing::ThrowsMessage<ParseError>(HasSubstr(what)))
      << text;
}

TEST(ArmDomain, EveryBadFieldIsAnErrorNamingTheFieldAndTheRule) {
  const std::string good = SmallArm();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return t;
  };
  ExpectError(with("\"links\": [1, 0.8]", "\"links\": [1]"), "field 'links'");
  ExpectError(with("\"links\": [1, 0.8]", "\"links\": [1, -2]"), "field 'links[1]'");
  ExpectError(with("\"links\": [1, 0.8]", "\"links\": [1, \"a\"]"), "links[1]");
  ExpectError(with("\"step_deg\": 30", "\"step_deg\": 0"), "field 'step_deg'");
  ExpectError(with("\"step_deg\": 30", "\"step_deg\": 0.01"), "configurations; at most");
  ExpectError(with("\"max\": 180", "\"max\": 170"), "whole number of steps");
  ExpectError(with("\"max\": 180", "\"max\": -30"), "must be larger than min");
  ExpectError(with("\"max\": 180", "\"max\": 400"), "field 'theta1.max'");
  ExpectError(with("\"type\": \"disc\"", "\"type\": \"box\""), "not an obstacle type");
  ExpectError(with("\"radius\": 0.3", "\"radius\": 0"), "field 'obstacles[0].radius'");
  ExpectError(with("[[1.2, 0.1], [1.7, 0.1], [1.45, 0.6]]", "[[1.2, 0.1], [1.7, 0.1]]"),
              "obstacles[1].points");
  ExpectError(with("\"check_sweep\": true", "\"check_sweep\": 1"), "field 'check_sweep'");
  ExpectError(with("\"base\": [0, 0]", "\"base\": [0, 0], \"color\": 1"), "not a known key");
  ExpectError(with("\"radius\": 0.35", "\"radius\": 0.001"), "there is no goal");
  ExpectError(with("\"A\": [0, 0]", "\"A\": [15, 0]"), "path_examples.A");
  ExpectError(with("\"A\": [0, 0]", "\"A\": [90, 0], \"A\": [0, 0]"), "appears twice");
  ExpectError(with("\"path_examples\"", "\"test\": {\"starts\": \"all\"}, \"path_examples\""),
              "random-non-goal");
  ExpectError(with("\"path_examples\"", "\"test\": {\"step_cap\": 0}, \"path_examples\""),
              "field 'test.step_cap'");
  ExpectError(with("\"links\"", "\"linkz\""), "not a known key");
  EXPECT_THAT([] { ArmDomain::FromFile("/nonexistent/arm.json", {}); },
              ::testing::ThrowsMessage<ParseError>(HasSubstr("/nonexistent/arm.json")));
}

}  // namespace
}  // namespace ggk
