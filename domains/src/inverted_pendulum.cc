#include "ggk/domains/inverted_pendulum.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>

#include "ggk/core/error.h"
#include "ggk/domains/domain_parameters.h"

namespace ggk {
namespace {

constexpr double kFallAngle = std::numbers::pi / 2.0;

}  // namespace

std::vector<DomainParameter> InvertedPendulumOptions::Parameters() {
  const NumberRule positive{0.0, 1e6, true};
  return {
      {"gravity", &gravity, NumberRule{0.0, 1e3}},
      {"pendulum_mass", &pendulum_mass, positive},
      {"cart_mass", &cart_mass, positive},
      {"length", &length, positive},
      {"force", &force, NumberRule{0.0, 1e6}},
      {"force_noise", &force_noise, NumberRule{0.0, 1e6}},
      {"dt", &dt, NumberRule{0.0, 10.0, true}},
      {"max_rate", &max_rate, positive},
      {"start_spread", &start_spread, NumberRule{0.0, 1.5}},
      {"test_steps", &test_steps, NumberRule{1, 1e7, false, false, true}},
      {"test_repetitions", &test_repetitions, NumberRule{1, 1e4, false, false, true}},
  };
}

void InvertedPendulumOptions::Validate() const {
  if (!(pendulum_mass > 0.0 && cart_mass > 0.0 && length > 0.0 && dt > 0.0 && max_rate > 0.0 &&
        gravity >= 0.0 && force >= 0.0 && force_noise >= 0.0)) {
    throw InvalidArgument(
        "inverted-pendulum: masses, length, dt and max_rate must be positive; gravity, force and "
        "force_noise non-negative");
  }
  if (!(start_spread >= 0.0 && start_spread < kFallAngle && start_spread < max_rate)) {
    throw InvalidArgument(fmt::format(
        "inverted-pendulum: start_spread = {} must be below pi/2 and max_rate", start_spread));
  }
  if (!(test_steps >= 1 && test_repetitions >= 1 && test_steps <= 1e7 && test_repetitions <= 1e4))
    throw InvalidArgument("inverted-pendulum: test_steps and test_repetitions must be at least 1");
}

InvertedPendulum::InvertedPendulum(const Options& options)
    : StateSpaceDomain(ValidatedTest(options, options.test_repetitions,
                                     ContinuousTestScore::kStepsBeforeFailure)),
      options_(options) {}

std::string InvertedPendulum::ActionName(ActionId a) const {
  static constexpr std::array<const char*, 3> kNames = {"left", "none", "right"};
  if (a < 0 || a >= 3) throw InvalidArgument(fmt::format("inverted-pendulum: no action {}", a));
  return kNames[static_cast<std::size_t>(a)];
}

Eigen::VectorXd InvertedPendulum::lower() const {
  return Eigen::Vector2d(-kFallAngle, -options_.max_rate);
}

Eigen::VectorXd InvertedPendulum::upper() const {
  return Eigen::Vector2d(kFallAngle, options_.max_rate);
}

bool InvertedPendulum::IsTerminal(const Eigen::VectorXd& s) const {
  return std::abs(s[0]) > kFallAngle;
}

Eigen::VectorXd InvertedPendulum::SampleStart(Rng& rng) const {
  const double w = options_.start_spread;
  const double theta = w * (2.0 * rng.UniformDouble() - 1.0);
  const double rate = w * (2.0 * rng.UniformDouble() - 1.0);
  return Eigen::Vector2d(theta, rate);
}

Eigen::VectorXd InvertedPendulum::TestStart(Rng& rng) const { return SampleStart(rng); }

double InvertedPendulum::Acceleration(double theta, double theta_dot, double u) const {
  const Options& o = options_;
  const double alpha = 1.0 / (o.pendulum_mass + o.cart_mass);
  const double c = std::cos(theta);
  const double numerator =
      o.gravity * std::sin(theta) -
      alpha * o.pendulum_mass * o.length * theta_dot * theta_dot * std::sin(2.0 * theta) / 2.0 -
      alpha * c * u;
  const double denominator = 4.0 * o.length / 3.0 - alpha * o.pendulum_mass * o.length * c * c;
  return numerator / denominator;
}

ContinuousTransition InvertedPendulum::Integrate(const Eigen::VectorXd& s, double u) const {
  const double acceleration = Acceleration(s[0], s[1], u);
  ContinuousTransition t;
  t.next = Eigen::Vector2d(s[0] + options_.dt * s[1], s[1] + options_.dt * acceleration);
  const bool fell = std::abs(t.next[0]) > kFallAngle;
  t.reward = fell ? -1.0 : 0.0;
  t.terminal = fell;
  t.failed = fell;
  return t;
}

ContinuousTransition InvertedPendulum::StepFrom(const Eigen::VectorXd& s, ActionId a,
                                                Rng& rng) const {
  CheckStep(s, a);
  const double noise = options_.force_noise * (2.0 * rng.UniformDouble() - 1.0);
  return Integrate(s, options_.force * static_cast<double>(a - 1) + noise);
}

std::vector<WeightedTransition> InvertedPendulum::Outcomes(const Eigen::VectorXd& s,
                                                           ActionId a) const {
  CheckStep(s, a);
  std::vector<WeightedTransition> out;
  for (const NoiseQuadrature& q : kUniform3) {
    out.push_back({q.weight, Integrate(s, options_.force * static_cast<double>(a - 1) +
                                              options_.force_noise * q.node)});
  }
  return out;
}

}  // namespace ggk
