#include "ggk/domains/mountain_car.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/domains/domain_parameters.h"

namespace ggk {
std::vector<DomainParameter> MountainCarOptions::Parameters() {
  const NumberRule any{-1e6, 1e6};
  const NumberRule positive{0.0, 1e6, true};
  return {
      {"min_position", &min_position, any},
      {"max_position", &max_position, any},
      {"max_speed", &max_speed, positive},
      {"goal_position", &goal_position, any},
      {"force", &force, positive},
      {"gravity", &gravity, NumberRule{0.0, 1e6}},
      {"start_low", &start_low, any},
      {"start_high", &start_high, any},
      {"test_position", &test_position, any},
      {"start_anywhere", &start_anywhere, NumberRule{0, 1, false, false, true}},
      {"test_steps", &test_steps, NumberRule{1, 1e7, false, false, true}},
  };
}

void MountainCarOptions::Validate() const {
  const auto require = [](bool ok, const std::string& rule) {
    if (!ok) throw InvalidArgument("mountain-car: " + rule);
  };
  require(
      min_position < max_position,
      fmt::format("min_position = {} must be below max_position = {}", min_position, max_position));
  require(goal_position > min_position && goal_position <= max_position,
          fmt::format("goal_position = {} must be in (min_position, max_position]", goal_position));
  require(start_low <= start_high && start_low >= min_position && start_high < goal_position,
          fmt::format("the start range [{}, {}) must lie in [min_position, goal_position)",
                      start_low, start_high));
  require(
      test_position >= min_position && test_position < goal_position,
      fmt::format("test_position = {} must lie in [min_position, goal_position)", test_position));
  require(max_speed > 0.0 && force > 0.0 && gravity >= 0.0,
          "max_speed and force must be positive, gravity non-negative");
  require(test_steps >= 1 && test_steps <= 1e7 && std::floor(test_steps) == test_steps,
          fmt::format("test_steps = {} must be an integer from 1 to 10^7", test_steps));
}

MountainCar::MountainCar(const Options& options)
    : StateSpaceDomain(ValidatedTest(options, 1, ContinuousTestScore::kRewardSum)),
      options_(options) {}

std::string MountainCar::ActionName(ActionId a) const {
  static constexpr std::array<const char*, 3> kNames = {"reverse", "coast", "forward"};
  if (a < 0 || a >= 3) throw InvalidArgument(fmt::format("mountain-car: no action {}", a));
  return kNames[static_cast<std::size_t>(a)];
}

Eigen::VectorXd MountainCar::lower() const {
  return Eigen::Vector2d(options_.min_position, -options_.max_speed);
}

Eigen::VectorXd MountainCar::upper() const {
  return Eigen::Vector2d(options_.max_position, options_.max_speed);
}

bool MountainCar::IsTerminal(const Eigen::VectorXd& s) const {
  return s[0] >= options_.goal_position;
}

Eigen::VectorXd MountainCar::SampleStart(Rng& rng) const {
  if (options_.start_anywhere != 0.0) {
    const double x = options_.min_position +
                     (options_.goal_position - options_.min_position) * rng.UniformDouble();
    const double v = options_.max_speed * (2.0 * rng.UniformDouble() - 1.0);
    return Eigen::Vector2d(x, v);
  }
  return Eigen::Vector2d(
      options_.start_low + (options_.start_high - options_.start_low) * rng.UniformDouble(), 0.0);
}

Eigen::VectorXd MountainCar::TestStart(Rng& /*rng*/) const {
  return Eigen::Vector2d(options_.test_position, 0.0);
}

ContinuousTransition MountainCar::Deterministic(const Eigen::VectorXd& s, ActionId a) const {
  CheckStep(s, a);
  const Options& o = options_;
  double v = s[1] + o.force * static_cast<double>(a - 1) - o.gravity * std::cos(3.0 * s[0]);
  v = std::clamp(v, -o.max_speed, o.max_speed);
  double x = std::clamp(s[0] + v, o.min_position, o.max_position);
  if (x <= o.min_position && v < 0.0) v = 0.0;
  ContinuousTransition t;
  t.next = Eigen::Vector2d(x, v);
  t.reward = -1.0;
  t.terminal = x >= o.goal_position;
  return t;
}

ContinuousTransition MountainCar::StepFrom(const Eigen::VectorXd& s, ActionId a,
                                           Rng& /*rng*/) const {
  return Deterministic(s, a);
}

std::vector<WeightedTransition> MountainCar::Outcomes(const Eigen::VectorXd& s, ActionId a) const {
  return {WeightedTransition{1.0, Deterministic(s, a)}};
}

}  // namespace ggk
