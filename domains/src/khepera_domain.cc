#include "ggk/domains/khepera_domain.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "ggk/core/error.h"

namespace ggk {
namespace {

constexpr const char* kActionNames[KheperaDomain::kNumActions] = {"forward", "left", "right",
                                                                  "backward"};
constexpr double kDegree = std::numbers::pi / 180.0;
// Random starts: attempts before the arena counts as having no free pose.
constexpr int kMaxStartAttempts = 100000;

class KheperaEpisode : public ContinuousEpisode {
 public:
  KheperaEpisode(const KheperaDomain& domain, const KheperaPose& pose, Rng& rng)
      : domain_(domain), pose_(pose), state_(domain.Sense(pose, &rng)) {}

  const Eigen::VectorXd& state() const override { return state_; }

  ContinuousTransition Step(ActionId a, Rng& rng) override {
    if (a < 0 || a >= KheperaDomain::kNumActions) {
      throw InvalidArgument(
          fmt::format("Khepera: action {} is outside [0, {})", a, KheperaDomain::kNumActions));
    }
    bool collided = false;
    pose_ = domain_.Move(pose_, a, &rng, &collided);
    state_ = domain_.Sense(pose_, &rng);
    ContinuousTransition t;
    t.next = state_;
    t.failed = collided;
    const KheperaDomain::Options& o = domain_.options();
    t.reward = collided ? o.collision_reward : (a == 0 ? o.forward_reward : 0.0);
    return t;
  }

  std::vector<double> Describe() const override {
    return {pose_.x, pose_.y, pose_.heading / kDegree};
  }

 private:
  const KheperaDomain& domain_;
  KheperaPose pose_;
  Eigen::VectorXd state_;
};

}  // namespace

void KheperaOptions::ReadRecon(const JsonField& f) {
  f.RequireObject();
  f.RequireKeys({"sensor_noise", "cone_deg", "wheel_slip", "action_ms"});
  if (const auto v = f.Get("sensor_noise")) sensor_noise = v->Number(kSensorNoiseRule);
  if (const auto v = f.Get("cone_deg")) cone_deg = v->Number(kConeRule);
  if (const auto v = f.Get("wheel_slip")) wheel_slip = v->Number(kSlipRule);
  if (const auto v = f.Get("action_ms")) action_ms = v->Number(kActionMsRule);
}

void KheperaOptions::Validate() const {
  const auto positive = [](double v, const char* field, double max) {
    if (!(v > 0.0 && v <= max)) {
      throw InvalidArgument(fmt::format("Khepera: {} = {} must be in (0, {}]", field, v, max));
    }
  };
  positive(robot_radius_mm, "robot_radius_mm", 1e4);
  positive(wheel_base_mm, "wheel_base_mm", 1e4);
  positive(mm_per_second_per_speed_unit, "mm_per_second_per_speed_unit", 1e6);
  positive(action_ms, "action_ms", 1e6);
  positive(cone_deg, "cone_deg", 180.0);
  for (const auto& speeds : wheel_speeds) {
    for (double v : speeds) {
      if (!std::isfinite(v) || std::abs(v) > 1e4)
        throw InvalidArgument(fmt::format("Khepera: wheel speed {} must be finite, |v| <= 1e4", v));
    }
  }
  if (!(wheel_slip >= 0.0 && wheel_slip < 1.0))
    throw InvalidArgument(fmt::format("Khepera: wheel_slip = {} must be in [0, 1)", wheel_slip));
  if (!(sensor_noise >= 0.0 && sensor_noise < 1.0))
    throw InvalidArgument(
        fmt::format("Khepera: sensor_noise = {} must be in [0, 1)", sensor_noise));
  if (rays_per_sensor < 1 || rays_per_sensor > 101) {
    throw InvalidArgument(
        fmt::format("Khepera: rays_per_sensor = {} must be in [1, 101]", rays_per_sensor));
  }
  if (substeps < 1 || substeps > 10000)
    throw InvalidArgument(fmt::format("Khepera: substeps = {} must be in [1, 10000]", substeps));
  if (!std::isfinite(forward_reward) || !std::isfinite(collision_reward))
    throw InvalidArgument("Khepera: rewards must be finite");
  if (test_steps < 1 || test_steps > 1000000)
    throw InvalidArgument(fmt::format("Khepera: test_steps = {} must be in [1, 1e6]", test_steps));
  if (test_repetitions < 1 || test_repetitions > 10000) {
    throw InvalidArgument(
        fmt::format("Khepera: test_repetitions = {} must be in [1, 10000]", test_repetitions));
  }
}

double KheperaDomain::SensorValue(double distance) {
  if (!(distance <= kCalibration.back()[0])) return 0.0;  // +infinity and NaN included
  if (distance <= kCalibration.front()[0]) return kCalibration.front()[1];
  for (std::size_t k = 1; k < kCalibration.size(); ++k) {
    if (distance <= kCalibration[k][0]) {
      const double x0 = kCalibration[k - 1][0];
      const double x1 = kCalibration[k][0];
      const double y0 = kCalibration[k - 1][1];
      const double y1 = kCalibration[k][1];
      return y0 + (y1 - y0) * (distance - x0) / (x1 - x0);
    }
  }
  return 0.0;
}

KheperaDomain::KheperaDomain(KheperaArena arena, const Options& options)
    : arena_(std::move(arena)), options_(options) {
  options_.Validate();
  test_.steps = options_.test_steps;
  test_.repetitions = options_.test_repetitions;
  if (arena_.has_start() &&
      arena_.DiscCollides({arena_.start().x, arena_.start().y}, options_.robot_radius_mm)) {
    throw InvalidArgument(fmt::format("{}: the start ({}, {}) collides", arena_.name(),
                                      arena_.start().x, arena_.start().y));
  }
}

KheperaDomain KheperaDomain::FromFile(const std::string& path, const Options& options) {
  options.Validate();
  return KheperaDomain(KheperaArena::FromFile(path, options.robot_radius_mm), options);
}

std::string KheperaDomain::ActionName(ActionId a) const {
  if (a < 0 || a >= kNumActions) {
    throw InvalidArgument(fmt::format("Khepera: action {} is outside [0, {})", a, kNumActions));
  }
  return kActionNames[a];
}

std::vector<std::string> KheperaDomain::StateNames() const {
  std::vector<std::string> names;
  for (int k = 1; k <= kNumSensors; ++k) names.push_back(fmt::format("s{}", k));
  return names;
}

Eigen::VectorXd KheperaDomain::Sense(const KheperaPose& pose, Rng* rng) const {
  Eigen::VectorXd values(kNumSensors);
  const double c = std::cos(pose.heading);
  const double s = std::sin(pose.heading);
  const int rays = options_.rays_per_sensor;
  const double max_range = kCalibration.back()[0];
  for (int k = 0; k < kNumSensors; ++k) {
    const auto& [px, py, heading_deg] = kSensorPoses[k];
    const Eigen::Vector2d origin(pose.x + c * px - s * py, pose.y + s * px + c * py);
    double sum = 0.0;
    double weights = 0.0;
    for (int r = 0; r < rays; ++r) {
      const double offset =
          rays == 1 ? 0.0 : (-0.5 + static_cast<double>(r) / (rays - 1)) * options_.cone_deg;
      const double weight = std::cos(offset * kDegree);
      const double angle = pose.heading + (heading_deg + offset) * kDegree;
      sum += weight * SensorValue(arena_.RayDistance(origin, angle, max_range));
      weights += weight;
    }
    double value = sum / weights;
    if (rng != nullptr && value > 0.0)
      value *= 1.0 + options_.sensor_noise * (2.0 * rng->UniformDouble() - 1.0);
    values[k] = std::clamp(std::round(value), 0.0, 1023.0);
  }
  return values;
}

KheperaPose KheperaDomain::Move(const KheperaPose& pose, ActionId a, Rng* rng,
                                bool* collided) const {
  const auto& speeds = options_.wheel_speeds[static_cast<std::size_t>(a)];
  double left = speeds[0] * options_.mm_per_second_per_speed_unit;
  double right = speeds[1] * options_.mm_per_second_per_speed_unit;
  if (rng != nullptr) {
    left *= 1.0 + options_.wheel_slip * (2.0 * rng->UniformDouble() - 1.0);
    right *= 1.0 + options_.wheel_slip * (2.0 * rng->UniformDouble() - 1.0);
  }
  const double v = 0.5 * (left + right);
  const double omega = (right - left) / options_.wheel_base_mm;
  const double dt = options_.action_ms / 1000.0 / options_.substeps;
  KheperaPose current = pose;
  *collided = false;
  for (int k = 0; k < options_.substeps; ++k) {
    KheperaPose next = current;
    // Exact integration of a constant (v, omega) over dt: an arc, or a line when omega = 0.
    if (std::abs(omega) < 1e-12) {
      next.x += v * dt * std::cos(current.heading);
      next.y += v * dt * std::sin(current.heading);
    } else {
      next.heading = current.heading + omega * dt;
      next.x += v / omega * (std::sin(next.heading) - std::sin(current.heading));
      next.y -= v / omega * (std::cos(next.heading) - std::cos(current.heading));
    }
    if (arena_.DiscCollides({next.x, next.y}, options_.robot_radius_mm)) {
      *collided = true;
      break;
    }
    current = next;
  }
  current.heading = std::remainder(current.heading, 2.0 * std::numbers::pi);
  return current;
}

std::unique_ptr<ContinuousEpisode> KheperaDomain::EpisodeAt(const KheperaPose& pose,
                                                            Rng& rng) const {
  if (arena_.DiscCollides({pose.x, pose.y}, options_.robot_radius_mm)) {
    throw InvalidArgument(
        fmt::format("{}: the pose ({}, {}) collides", arena_.name(), pose.x, pose.y));
  }
  return std::make_unique<KheperaEpisode>(*this, pose, rng);
}

std::unique_ptr<ContinuousEpisode> KheperaDomain::Reset(Rng& rng) const {
  for (int attempt = 0; attempt < kMaxStartAttempts; ++attempt) {
    KheperaPose pose;
    pose.x = rng.UniformDouble() * arena_.width();
    pose.y = rng.UniformDouble() * arena_.height();
    pose.heading = (2.0 * rng.UniformDouble() - 1.0) * std::numbers::pi;
    if (!arena_.DiscCollides({pose.x, pose.y}, options_.robot_radius_mm))
      return EpisodeAt(pose, rng);
  }
  throw InvalidArgument(
      fmt::format("{}: no free start pose found in {} draws", arena_.name(), kMaxStartAttempts));
}

std::unique_ptr<ContinuousEpisode> KheperaDomain::ResetToTestStart(Rng& rng) const {
  if (!arena_.has_start()) return nullptr;
  return EpisodeAt(arena_.start(), rng);
}

}  // namespace ggk
