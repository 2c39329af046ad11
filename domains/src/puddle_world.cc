#include "ggk/domains/puddle_world.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/domains/arm_geometry.h"
#include "ggk/domains/domain_parameters.h"

namespace ggk {
namespace {

constexpr std::array<std::array<double, 4>, 2> kPuddles = {{
    {0.1, 0.75, 0.45, 0.75},
    {0.45, 0.4, 0.45, 0.8},
}};
// up, down, left, right
constexpr std::array<std::array<double, 2>, 4> kDirections = {{{0, 1}, {0, -1}, {-1, 0}, {1, 0}}};

}  // namespace

std::vector<DomainParameter> PuddleWorldOptions::Parameters() {
  const NumberRule unit{0.0, 1.0};
  const NumberRule count{1, 1e7, false, false, true};
  return {
      {"step", &step, NumberRule{0.0, 1.0, true}},
      {"noise", &noise, NumberRule{0.0, 1.0}},
      {"puddle_radius", &puddle_radius, NumberRule{0.0, 1.0}},
      {"puddle_penalty", &puddle_penalty, NumberRule{0.0, 1e6}},
      {"goal_sum", &goal_sum, NumberRule{0.0, 2.0, true}},
      {"test_x", &test_x, unit},
      {"test_y", &test_y, unit},
      {"test_steps", &test_steps, count},
      {"test_repetitions", &test_repetitions, NumberRule{1, 1e4, false, false, true}},
  };
}

void PuddleWorldOptions::Validate() const {
  if (!(step > 0.0 && step <= 1.0 && noise >= 0.0 && noise <= 1.0 && puddle_radius >= 0.0 &&
        puddle_penalty >= 0.0 && goal_sum > 0.0 && goal_sum <= 2.0)) {
    throw InvalidArgument(
        "puddle-world: step must be in (0, 1], noise and puddle_radius in [0, 1], puddle_penalty "
        "non-negative, goal_sum in (0, 2]");
  }
  if (!(test_x >= 0.0 && test_x <= 1.0 && test_y >= 0.0 && test_y <= 1.0) ||
      test_x + test_y >= goal_sum) {
    throw InvalidArgument(fmt::format(
        "puddle-world: the test start ({}, {}) must lie in the unit square outside the goal "
        "x + y >= {}",
        test_x, test_y, goal_sum));
  }
  if (!(test_steps >= 1 && test_repetitions >= 1 && test_steps <= 1e7 && test_repetitions <= 1e4))
    throw InvalidArgument("puddle-world: test_steps and test_repetitions must be at least 1");
}

PuddleWorld::PuddleWorld(const Options& options)
    : StateSpaceDomain(
          ValidatedTest(options, options.test_repetitions, ContinuousTestScore::kRewardSum)),
      options_(options) {}

std::string PuddleWorld::ActionName(ActionId a) const {
  static constexpr std::array<const char*, 4> kNames = {"up", "down", "left", "right"};
  if (a < 0 || a >= 4) throw InvalidArgument(fmt::format("puddle-world: no action {}", a));
  return kNames[static_cast<std::size_t>(a)];
}

bool PuddleWorld::IsTerminal(const Eigen::VectorXd& s) const {
  return s[0] + s[1] >= options_.goal_sum;
}

Eigen::VectorXd PuddleWorld::SampleStart(Rng& rng) const {
  for (;;) {
    const double x = rng.UniformDouble();
    const double y = rng.UniformDouble();
    if (x + y < options_.goal_sum) return Eigen::Vector2d(x, y);
  }
}

Eigen::VectorXd PuddleWorld::TestStart(Rng& /*rng*/) const {
  return Eigen::Vector2d(options_.test_x, options_.test_y);
}

double PuddleWorld::Reward(const Eigen::Vector2d& p) const {
  double reward = -1.0;
  for (const auto& puddle : kPuddles) {
    const double depth =
        options_.puddle_radius - PointSegmentDistance(p, Eigen::Vector2d(puddle[0], puddle[1]),
                                                      Eigen::Vector2d(puddle[2], puddle[3]));
    if (depth > 0.0) reward -= options_.puddle_penalty * depth;
  }
  return reward;
}

ContinuousTransition PuddleWorld::Move(const Eigen::VectorXd& s, ActionId a, double nx,
                                       double ny) const {
  const auto& d = kDirections[static_cast<std::size_t>(a)];
  const Eigen::Vector2d p(std::clamp(s[0] + options_.step * d[0] + nx, 0.0, 1.0),
                          std::clamp(s[1] + options_.step * d[1] + ny, 0.0, 1.0));
  ContinuousTransition t;
  t.next = p;
  t.reward = Reward(p);
  t.terminal = p[0] + p[1] >= options_.goal_sum;
  return t;
}

ContinuousTransition PuddleWorld::StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const {
  CheckStep(s, a);
  const double nx = options_.noise * rng.Normal();
  const double ny = options_.noise * rng.Normal();
  return Move(s, a, nx, ny);
}

std::vector<WeightedTransition> PuddleWorld::Outcomes(const Eigen::VectorXd& s, ActionId a) const {
  CheckStep(s, a);
  return GaussianOutcomes2(options_.noise,
                           [&](double nx, double ny) { return Move(s, a, nx, ny); });
}

}  // namespace ggk
