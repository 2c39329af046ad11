#include "ggk/domains/acrobot.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ggk/core/error.h"
#include "ggk/domains/domain_parameters.h"

namespace ggk {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxRate1 = 4.0 * kPi;
constexpr double kMaxRate2 = 9.0 * kPi;

// Wraps an angle into [-pi, pi).
double Wrap(double angle) {
  const double two_pi = 2.0 * kPi;
  double a = std::fmod(angle + kPi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - kPi;
}

}  // namespace

std::vector<DomainParameter> AcrobotOptions::Parameters() {
  return {
      {"dt", &dt, NumberRule{0.0, 10.0, true}},
      {"test_steps", &test_steps, NumberRule{1, 1e7, false, false, true}},
  };
}

void AcrobotOptions::Validate() const {
  if (!(dt > 0.0 && dt <= 10.0 && test_steps >= 1 && test_steps <= 1e7))
    throw InvalidArgument("acrobot: dt must be in (0, 10], test_steps from 1 to 10^7");
}

Acrobot::Acrobot(const Options& options)
    : StateSpaceDomain(ValidatedTest(options, 1, ContinuousTestScore::kRewardSum)),
      options_(options) {}

std::string Acrobot::ActionName(ActionId a) const {
  static constexpr std::array<const char*, 3> kNames = {"negative", "none", "positive"};
  if (a < 0 || a >= 3) throw InvalidArgument(fmt::format("acrobot: no action {}", a));
  return kNames[static_cast<std::size_t>(a)];
}

Eigen::VectorXd Acrobot::lower() const {
  return Eigen::Vector4d(-kPi, -kPi, -kMaxRate1, -kMaxRate2);
}

Eigen::VectorXd Acrobot::upper() const { return Eigen::Vector4d(kPi, kPi, kMaxRate1, kMaxRate2); }

bool Acrobot::IsTerminal(const Eigen::VectorXd& s) const {
  return -std::cos(s[0]) - std::cos(s[0] + s[1]) > 1.0;
}

Eigen::VectorXd Acrobot::SampleStart(Rng& rng) const {
  Eigen::Vector4d s;
  for (int i = 0; i < 4; ++i) s[i] = 0.1 * (2.0 * rng.UniformDouble() - 1.0);
  return s;
}

Eigen::VectorXd Acrobot::TestStart(Rng& /*rng*/) const { return Eigen::Vector4d::Zero(); }

Eigen::Vector4d Acrobot::Derivative(const Eigen::Vector4d& s, double tau) {
  const double m1 = kMass1, m2 = kMass2, l1 = kLink1, lc1 = kCenter1, lc2 = kCenter2;
  const double i1 = kInertia, i2 = kInertia, g = kGravity;
  const double th1 = s[0], th2 = s[1], dth1 = s[2], dth2 = s[3];
  const double d1 =
      m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * std::cos(th2)) + i1 + i2;
  const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(th2)) + i2;
  const double phi2 = m2 * lc2 * g * std::cos(th1 + th2 - kPi / 2.0);
  const double phi1 = -m2 * l1 * lc2 * dth2 * dth2 * std::sin(th2) -
                      2.0 * m2 * l1 * lc2 * dth2 * dth1 * std::sin(th2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(th1 - kPi / 2.0) + phi2;
  const double ddth2 = (tau + d2 / d1 * phi1 - phi2) / (m2 * lc2 * lc2 + i2 - d2 * d2 / d1);
  const double ddth1 = -(d2 * ddth2 + phi1) / d1;
  return Eigen::Vector4d(dth1, dth2, ddth1, ddth2);
}

ContinuousTransition Acrobot::Deterministic(const Eigen::VectorXd& s, ActionId a) const {
  CheckStep(s, a);
  const double tau = static_cast<double>(a - 1);
  const double h = options_.dt;
  const Eigen::Vector4d y = s;
  const Eigen::Vector4d k1 = Derivative(y, tau);
  const Eigen::Vector4d k2 = Derivative(y + h / 2.0 * k1, tau);
  const Eigen::Vector4d k3 = Derivative(y + h / 2.0 * k2, tau);
  const Eigen::Vector4d k4 = Derivative(y + h * k3, tau);
  Eigen::Vector4d next = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  next[0] = Wrap(next[0]);
  next[1] = Wrap(next[1]);
  next[2] = std::clamp(next[2], -kMaxRate1, kMaxRate1);
  next[3] = std::clamp(next[3], -kMaxRate2, kMaxRate2);
  ContinuousTransition t;
  t.next = next;
  t.reward = -1.0;
  t.terminal = IsTerminal(t.next);
  return t;
}

ContinuousTransition Acrobot::StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& /*rng*/) const {
  return Deterministic(s, a);
}

std::vector<WeightedTransition> Acrobot::Outcomes(const Eigen::VectorXd& s, ActionId a) const {
  return {WeightedTransition{1.0, Deterministic(s, a)}};
}

}  // namespace ggk
