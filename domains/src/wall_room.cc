#include "ggk/domains/wall_room.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ggk/core/error.h"

namespace ggk {
namespace {

// up, down, left, right
constexpr std::array<std::array<double, 2>, 4> kDirections = {{{0, 1}, {0, -1}, {-1, 0}, {1, 0}}};

}  // namespace

std::vector<DomainParameter> WallRoomOptions::Parameters() {
  const NumberRule length{0.0, 1e6, true};
  const NumberRule at{0.0, 1e6};
  const NumberRule count{1, 1e7, false, false, true};
  return {
      {"size", &size, length},
      {"wall_x", &wall_x, at},
      {"wall_top", &wall_top, at},
      {"step", &step, length},
      {"noise", &noise, at},
      {"goal_x", &goal_x, at},
      {"goal_y", &goal_y, at},
      {"goal_radius", &goal_radius, length},
      {"test_steps", &test_steps, count},
      {"test_repetitions", &test_repetitions, NumberRule{1, 1e5, false, false, true}},
  };
}

void WallRoomOptions::Validate() const {
  if (!(size > 0.0 && size <= 1e6 && step > 0.0 && step <= size && noise >= 0.0 && noise <= size)) {
    throw InvalidArgument(
        "wall-room: size must be in (0, 10^6], step in (0, size], noise in [0, size]");
  }
  if (!(wall_x > 0.0 && wall_x < size && wall_top >= 0.0 && wall_top <= size)) {
    throw InvalidArgument(fmt::format(
        "wall-room: the wall x = {}, 0 <= y <= {} must lie inside the box (0 < wall_x < {}, "
        "wall_top in [0, {}])",
        wall_x, wall_top, size, size));
  }
  if (!(goal_x >= 0.0 && goal_x <= size && goal_y >= 0.0 && goal_y <= size && goal_radius > 0.0 &&
        goal_radius < size / 2)) {
    throw InvalidArgument(fmt::format(
        "wall-room: the goal disc at ({}, {}) of radius {} must be centred in the box with a "
        "radius below size / 2",
        goal_x, goal_y, goal_radius));
  }
  if (!(test_steps >= 1 && test_steps <= 1e7 && test_repetitions >= 1 && test_repetitions <= 1e5))
    throw InvalidArgument("wall-room: test_steps and test_repetitions must be at least 1");
}

WallRoom::WallRoom(const Options& options)
    : StateSpaceDomain(
          ValidatedTest(options, options.test_repetitions, ContinuousTestScore::kRewardSum)),
      options_(options) {}

std::string WallRoom::ActionName(ActionId a) const {
  static constexpr std::array<const char*, 4> kNames = {"up", "down", "left", "right"};
  if (a < 0 || a >= 4) throw InvalidArgument(fmt::format("wall-room: no action {}", a));
  return kNames[static_cast<std::size_t>(a)];
}

bool WallRoom::IsTerminal(const Eigen::VectorXd& s) const {
  return std::hypot(s[0] - options_.goal_x, s[1] - options_.goal_y) <= options_.goal_radius;
}

Eigen::VectorXd WallRoom::SampleStart(Rng& rng) const {
  for (;;) {
    const Eigen::Vector2d s(options_.size * rng.UniformDouble(),
                            options_.size * rng.UniformDouble());
    if (!IsTerminal(s)) return s;
  }
}

Eigen::VectorXd WallRoom::TestStart(Rng& rng) const { return SampleStart(rng); }

bool WallRoom::Crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const bool left_a = a[0] < options_.wall_x;
  const bool left_b = b[0] < options_.wall_x;
  if (left_a == left_b) return false;
  // Where the straight way meets the wall's line.
  const double f = (options_.wall_x - a[0]) / (b[0] - a[0]);
  const double y = a[1] + f * (b[1] - a[1]);
  return y < options_.wall_top;
}

ContinuousTransition WallRoom::Move(const Eigen::VectorXd& s, ActionId a, double nx,
                                    double ny) const {
  const auto& d = kDirections[static_cast<std::size_t>(a)];
  Eigen::Vector2d p(std::clamp(s[0] + options_.step * d[0] + nx, 0.0, options_.size),
                    std::clamp(s[1] + options_.step * d[1] + ny, 0.0, options_.size));
  if (Crosses(Eigen::Vector2d(s[0], s[1]), p)) p = Eigen::Vector2d(s[0], s[1]);
  ContinuousTransition t;
  t.next = p;
  t.terminal = IsTerminal(p);
  t.reward = t.terminal ? 1.0 : 0.0;
  return t;
}

ContinuousTransition WallRoom::StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const {
  CheckStep(s, a);
  const double nx = options_.noise * rng.Normal();
  const double ny = options_.noise * rng.Normal();
  return Move(s, a, nx, ny);
}

std::vector<WeightedTransition> WallRoom::Outcomes(const Eigen::VectorXd& s, ActionId a) const {
  CheckStep(s, a);
  return GaussianOutcomes2(options_.noise,
                           [&](double nx, double ny) { return Move(s, a, nx, ny); });
}

}  // namespace ggk
