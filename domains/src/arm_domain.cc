#include "ggk/domains/arm_domain.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/core/json_value.h"
#include "ggk/core/memory_budget.h"

namespace ggk {
namespace {

constexpr const char* kActionNames[ArmDomain::kNumActions] = {"shoulder+", "shoulder-", "elbow+",
                                                              "elbow-"};
constexpr int kJoint[ArmDomain::kNumActions] = {0, 0, 1, 1};
constexpr int kSign[ArmDomain::kNumActions] = {1, -1, 1, -1};
// Lengths and coordinates: finite and at most this in magnitude (a workspace, not a number
// stress test).
constexpr double kMaxLength = 1e6;

Eigen::Vector2d ReadPoint(const JsonField& f) {
  const std::vector<JsonField> xy = f.List(2);
  if (xy.size() != 2) f.Fail(fmt::format("must be a point [x, y], not a list of {}", xy.size()));
  return {xy[0].Number(-kMaxLength, kMaxLength), xy[1].Number(-kMaxLength, kMaxLength)};
}

ArmDomain::JointRange ReadRange(const JsonField& f, double step) {
  f.RequireKeys({"min", "max"});
  ArmDomain::JointRange range;
  range.min = f.Required("min").Number(-360.0, 360.0);
  const JsonField max_field = f.Required("max");
  range.max = max_field.Number(-360.0, 360.0);
  if (range.max <= range.min) {
    max_field.Fail(fmt::format("= {} must be larger than min = {}", range.max, range.min));
  }
  const double steps = (range.max - range.min) / step;
  const double rounded = std::round(steps);
  if (std::abs(steps - rounded) > 1e-9 * std::max(1.0, steps)) {
    max_field.Fail(fmt::format("= {}: max - min = {} must be a whole number of steps of {} degrees",
                               range.max, range.max - range.min, step));
  }
  range.count = static_cast<int>(rounded) + 1;
  return range;
}

ArmObstacle ReadObstacle(const JsonField& f) {
  f.RequireObject();
  const std::string& type = f.Required("type").String();
  ArmObstacle obstacle;
  if (type == "disc") {
    f.RequireKeys({"type", "center", "radius"});
    obstacle.shape = ArmObstacle::Shape::kDisc;
    obstacle.center = ReadPoint(f.Required("center"));
    obstacle.radius = f.Required("radius").Number(0.0, kMaxLength);
    if (obstacle.radius <= 0.0) f.Required("radius").Fail("must be positive");
  } else if (type == "polygon") {
    f.RequireKeys({"type", "points"});
    obstacle.shape = ArmObstacle::Shape::kPolygon;
    const JsonField points = f.Required("points");
    const std::vector<JsonField> items = points.List(3);
    if (items.size() < 3 || items.size() > 10000)
      points.Fail(fmt::format("has {} points; a polygon needs 3 to 10000", items.size()));
    for (const JsonField& p : items) obstacle.points.push_back(ReadPoint(p));
  } else {
    f.Required("type").Fail(
        fmt::format("= '{}' is not an obstacle type (known: disc, polygon)", Printable(type)));
  }
  return obstacle;
}

}  // namespace

ArmDomain ArmDomain::FromFile(const std::string& path, const Options& options) {
  if (CheckInputFile(path, "JSON geometry file") > kMaxFileBytes) {
    throw ParseError(
        path, 0, 0,
        fmt::format("is larger than the {} bytes an arm geometry file may have", kMaxFileBytes));
  }
  return FromJson(JsonValue::ParseFile(path), path, options);
}

ArmDomain ArmDomain::FromString(std::string_view text, const std::string& source,
                                const Options& options) {
  return FromJson(JsonValue::Parse(text, source), source, options);
}

ArmDomain ArmDomain::FromJson(const JsonValue& root, const std::string& source,
                              const Options& options) {
  const JsonField f(root, source, "");
  f.RequireKeys({"description", "links", "link_thickness", "base", "theta1", "theta2", "step_deg",
                 "check_sweep", "sweep_step_deg", "obstacles", "object", "test", "path_examples"});
  ArmDomain arm;
  arm.name_ = source;
  if (auto d = f.Get("description")) d->String(100000);

  const JsonField links = f.Required("links");
  const std::vector<JsonField> lengths = links.List(2);
  if (lengths.size() != 2)
    links.Fail(fmt::format("must list the two link lengths [l1, l2], not {}", lengths.size()));
  ArmGeometry& g = arm.geometry_;
  g.link1 = lengths[0].Number(0.0, kMaxLength);
  g.link2 = lengths[1].Number(0.0, kMaxLength);
  if (g.link1 <= 0.0) lengths[0].Fail("must be positive");
  if (g.link2 <= 0.0) lengths[1].Fail("must be positive");
  if (auto t = f.Get("link_thickness")) g.link_thickness = t->Number(0.0, kMaxLength);
  g.base = ReadPoint(f.Required("base"));

  const JsonField step = f.Required("step_deg");
  arm.step_deg_ = step.Number(0.01, 90.0);
  arm.theta1_ = ReadRange(f.Required("theta1"), arm.step_deg_);
  arm.theta2_ = ReadRange(f.Required("theta2"), arm.step_deg_);
  const long long configurations = static_cast<long long>(arm.theta1_.count) * arm.theta2_.count;
  if (configurations > kMaxConfigurations) {
    step.Fail(fmt::format(
        "= {} makes a grid of {} x {} = {} configurations; at most {} are allowed", arm.step_deg_,
        arm.theta1_.count, arm.theta2_.count, configurations, kMaxConfigurations));
  }
  if (auto c = f.Get("check_sweep")) arm.check_sweep_ = c->Boolean();
  arm.sweep_step_deg_ = std::min(1.0, arm.step_deg_);
  if (auto c = f.Get("sweep_step_deg")) {
    arm.sweep_step_deg_ = c->Number(1e-3, std::min(1.0, arm.step_deg_));
  }

  const JsonField obstacles = f.Required("obstacles");
  for (const JsonField& o : obstacles.List(0)) g.obstacles.push_back(ReadObstacle(o));
  const JsonField object = f.Required("object");
  object.RequireKeys({"center", "radius"});
  g.object_center = ReadPoint(object.Required("center"));
  g.object_radius = object.Required("radius").Number(0.0, kMaxLength);
  if (g.object_radius <= 0.0) object.Required("radius").Fail("must be positive");

  // The states: collision-free configurations, theta1-major.
  MemoryEstimate memory = Memory(static_cast<double>(configurations), kNumActions);
  memory.Add("the configuration index", static_cast<double>(configurations), sizeof(StateId));
  memory.Check(fmt::format("an arm state grid of {} configurations", configurations));
  const auto angle1 = [&](int i) { return arm.theta1_.min + i * arm.step_deg_; };
  const auto angle2 = [&](int i) { return arm.theta2_.min + i * arm.step_deg_; };
  arm.state_at_.assign(static_cast<std::size_t>(configurations), -1);
  std::vector<std::uint8_t> is_goal;
  for (int i1 = 0; i1 < arm.theta1_.count; ++i1) {
    for (int i2 = 0; i2 < arm.theta2_.count; ++i2) {
      if (g.Collides(angle1(i1), angle2(i2))) continue;
      arm.state_at_[static_cast<std::size_t>(i1) * arm.theta2_.count + i2] =
          static_cast<StateId>(arm.index1_.size());
      arm.index1_.push_back(i1);
      arm.index2_.push_back(i2);
      is_goal.push_back(g.Touches(angle1(i1), angle2(i2)) ? 1 : 0);
    }
  }
  const int n = static_cast<int>(arm.index1_.size());
  if (n == 0) obstacles.Fail("leave no collision-free configuration on the joint grid");
  if (std::find(is_goal.begin(), is_goal.end(), 1) == is_goal.end()) {
    object.Fail(
        "is touched by no collision-free configuration of the grid, so there is no goal; move it "
        "within reach or enlarge its radius");
  }
  // Moves: one step on one joint, disallowed off the range, into a collision, or (check_sweep)
  // through one at an intermediate angle.
  const int substeps = arm.check_sweep_
                           ? static_cast<int>(std::ceil(arm.step_deg_ / arm.sweep_step_deg_ - 1e-9))
                           : 1;
  std::vector<StateId> successor(static_cast<std::size_t>(n) * kNumActions, -1);
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < kNumActions; ++a) {
      const int d1 = kJoint[a] == 0 ? kSign[a] : 0;  // the move in grid steps
      const int d2 = kJoint[a] == 1 ? kSign[a] : 0;
      const StateId next = arm.StateAtIndex(arm.index1_[s] + d1, arm.index2_[s] + d2);
      if (next < 0) continue;
      bool blocked = false;
      for (int k = 1; k < substeps && !blocked; ++k) {
        const double fraction = static_cast<double>(k) / substeps;
        blocked = g.Collides(angle1(arm.index1_[s]) + d1 * fraction * arm.step_deg_,
                             angle2(arm.index2_[s]) + d2 * fraction * arm.step_deg_);
      }
      if (!blocked) successor[static_cast<std::size_t>(s) * kNumActions + a] = next;
    }
  }
  arm.Finish(options.goal_convention, {kActionNames, kActionNames + kNumActions},
             std::move(successor), std::move(is_goal));

  // A configuration named in the file: on the grid, collision-free and (for starts) not a goal.
  const auto read_state = [&](const JsonField& p, bool allow_goal) {
    const std::vector<JsonField> angles = p.List(2);
    if (angles.size() != 2)
      p.Fail(fmt::format("must be joint angles [theta1, theta2], not a list of {}", angles.size()));
    const double t1 = angles[0].Number(-360.0, 360.0);
    const double t2 = angles[1].Number(-360.0, 360.0);
    const StateId s = arm.StateAt(t1, t2);
    if (s < 0) {
      p.Fail(
          fmt::format("= [{}, {}] is not a collision-free configuration on the {}-degree grid "
                      "of the joint ranges",
                      t1, t2, arm.step_deg_));
    }
    if (!allow_goal && arm.IsGoal(s)) p.Fail(fmt::format("= [{}, {}] is a goal", t1, t2));
    return s;
  };

  // The test: starts and step cap (defaults: every non-goal state, 2 x the largest distance).
  arm.test_.kind = "random-non-goal";
  int largest = 0;
  for (int d : arm.DistanceToGoal()) largest = std::max(largest, d);
  arm.test_.step_cap = std::max(1, 2 * largest);
  std::optional<JsonField> starts;
  if (auto test = f.Get("test")) {
    test->RequireKeys({"starts", "step_cap"});
    starts = test->Get("starts");
    if (auto cap = test->Get("step_cap"))
      arm.test_.step_cap = static_cast<int>(cap->Integer(1, 100'000'000));
  }
  if (starts && starts->value().kind() == JsonValue::Kind::kString) {
    if (starts->String() != "random-non-goal")
      starts->Fail("must be \"random-non-goal\" or a list of [theta1, theta2] starts");
    starts.reset();
  }
  if (starts) {
    arm.test_.kind = "listed";
    for (const JsonField& p : starts->List(1)) arm.test_.starts.push_back(read_state(p, false));
  } else {
    for (StateId s = 0; s < n; ++s) {
      if (!arm.IsGoal(s)) arm.test_.starts.push_back(s);
    }
  }
  if (auto examples = f.Get("path_examples")) {
    examples->RequireObject();
    for (const JsonValue::Member& m : examples->value().members()) {
      arm.path_examples_.emplace_back(m.key, read_state(examples->Member(m), true));
    }
  }
  return arm;
}

Eigen::VectorXd ArmDomain::Coordinates(StateId s) const {
  Eigen::VectorXd c(2);
  c << theta1_.min + index1_[s] * step_deg_, theta2_.min + index2_[s] * step_deg_;
  return c;
}

std::vector<std::string> ArmDomain::DescriptionNames() const {
  return {"elbow_x", "elbow_y", "hand_x", "hand_y"};
}

std::vector<double> ArmDomain::Describe(StateId s) const {
  const Eigen::VectorXd c = Coordinates(s);
  const ArmPose pose = geometry_.Pose(c[0], c[1]);
  return {pose.elbow.x(), pose.elbow.y(), pose.hand.x(), pose.hand.y()};
}

StateId ArmDomain::StateAtIndex(int i1, int i2) const {
  if (i1 < 0 || i1 >= theta1_.count || i2 < 0 || i2 >= theta2_.count) return -1;
  return state_at_[static_cast<std::size_t>(i1) * theta2_.count + i2];
}

StateId ArmDomain::StateAt(double theta1_deg, double theta2_deg) const {
  const double i1 = (theta1_deg - theta1_.min) / step_deg_;
  const double i2 = (theta2_deg - theta2_.min) / step_deg_;
  const double r1 = std::round(i1);
  const double r2 = std::round(i2);
  if (std::abs(i1 - r1) > 1e-9 || std::abs(i2 - r2) > 1e-9) return -1;
  if (r1 < 0 || r2 < 0 || r1 >= theta1_.count || r2 >= theta2_.count) return -1;
  return StateAtIndex(static_cast<int>(r1), static_cast<int>(r2));
}

}  // namespace ggk
