#pragma once
/// \file
/// A simulated Khepera robot (paper section 6.2; REFERENCE section 7): a 2-D kinematic
/// differential-drive robot with eight infra-red sensors in a KheperaArena. The state is the eight
/// sensor values (0 to 1023), the actions forward, left, right and backward; reward +1 for a
/// forward move, -2 for a move that collides (stopped where it would touch), 0 otherwise.
/// Parameters marked RECON are reconstructions (the paper does not give them), each a named
/// option with that default (docs/khepera.md).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/json_value.h"
#include "ggk/core/number_rule.h"
#include "ggk/domains/khepera_arena.h"

namespace ggk {

/// The simulator's parameters (KheperaDomain::Options).
struct KheperaOptions {
  /// Robot radius (the Khepera I is 55 mm across) and wheel base, mm.
  double robot_radius_mm = 27.5;
  double wheel_base_mm = 53.0;
  /// RECON: wheel speeds (left, right) in pulses per 10 ms, in action order forward, left,
  /// right, backward.
  std::array<std::array<double, 2>, 4> wheel_speeds = {{
      {10.0, 10.0},
      {-5.0, 5.0},
      {5.0, -5.0},
      {-10.0, -10.0},
  }};
  /// One pulse per 10 ms is 8 mm/s.
  double mm_per_second_per_speed_unit = 8.0;
  /// RECON: how long an action's wheel speeds are held, ms.
  double action_ms = 200.0;
  /// RECON: each wheel's speed is multiplied by 1 + U(-slip, slip) per action.
  double wheel_slip = 0.1;
  /// Each sensor value is multiplied by 1 + U(-noise, noise) (about 10%).
  double sensor_noise = 0.1;
  /// RECON: rays averaged over a sensor's cone (weights cos(angle), normalised), and the cone's
  /// full opening in degrees.
  int rays_per_sensor = 5;
  double cone_deg = 30.0;
  /// RECON: collision checks per action (the move stops at the last free check).
  int substeps = 10;
  double forward_reward = 1.0;
  double collision_reward = -2.0;
  /// The test (paper: 150 steps from the fixed start, stop on collision, 5 repetitions).
  int test_steps = 150;
  int test_repetitions = 5;
  /// \throws InvalidArgument naming the field, value and rule.
  void Validate() const;

  /// The rules of the reconstructed (RECON) parameters a config may set (the experiment key
  /// `simulator`, sensitivity studies): sensor_noise, cone_deg, wheel_slip, action_ms.
  static constexpr NumberRule kSensorNoiseRule{0.0, 1.0, false, true};
  static constexpr NumberRule kConeRule{0.0, 180.0, true, false};
  static constexpr NumberRule kSlipRule{0.0, 1.0, false, true};
  static constexpr NumberRule kActionMsRule{1.0, 1e5};
  /// Reads those four from the object `f` (each optional; the others keep their values).
  /// \throws ParseError naming the field, value and rule, or an unknown key.
  void ReadRecon(const JsonField& f);
};

class KheperaDomain : public ContinuousDomain {
 public:
  static constexpr int kNumActions = 4;
  static constexpr int kNumSensors = 8;
  /// The sensors' poses on the robot: x forward, y left (mm) and heading (degrees), in the order
  /// s1..s8 of Eq. 20 (left 90, left 45, front-left, front-right, right 45, right 90, back-right,
  /// back-left).
  static constexpr std::array<std::array<double, 3>, kNumSensors> kSensorPoses = {{
      {9.5, 23.0, 90.0},
      {18.0, 17.5, 45.0},
      {24.5, 5.5, 0.0},
      {24.5, -5.5, 0.0},
      {18.0, -17.5, -45.0},
      {9.5, -23.0, -90.0},
      {-23.0, -9.5, 180.0},
      {-23.0, 9.5, 180.0},
  }};

  using Options = KheperaOptions;

  /// The calibration of one sensor: value at distance (mm), interpolated linearly; 1023 closer
  /// than the first distance, 0 beyond the last (REFERENCE section 7).
  static constexpr std::array<std::array<double, 2>, 11> kCalibration = {{
      {8.0, 1023.0},
      {10.0, 1000.0},
      {20.0, 450.0},
      {30.0, 275.0},
      {40.0, 190.0},
      {50.0, 150.0},
      {60.0, 125.0},
      {70.0, 110.0},
      {80.0, 100.0},
      {90.0, 90.0},
      {100.0, 80.0},
  }};
  /// The noise-free value of a sensor whose obstacle is `distance` mm away (+infinity: 0).
  static double SensorValue(double distance);

  KheperaDomain(KheperaArena arena, const Options& options);
  /// Reads the arena from `path` (KheperaArena::FromFile).
  static KheperaDomain FromFile(const std::string& path, const Options& options);

  std::string name() const override { return "khepera:" + arena_.name(); }
  int dimension() const override { return kNumSensors; }
  int num_actions() const override { return kNumActions; }
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override;
  std::unique_ptr<ContinuousEpisode> Reset(Rng& rng) const override;
  /// The arena's start; nullptr when its file gives none.
  std::unique_ptr<ContinuousEpisode> ResetToTestStart(Rng& rng) const override;
  const ContinuousTestProtocol* test_protocol() const override {
    return arena_.has_start() ? &test_ : nullptr;
  }
  /// x, y (mm) and heading (degrees).
  std::vector<std::string> DescriptionNames() const override { return {"x", "y", "heading_deg"}; }

  const KheperaArena& arena() const { return arena_; }
  const Options& options() const { return options_; }
  /// An episode at `pose` (tests, map building). \throws InvalidArgument when the pose collides.
  std::unique_ptr<ContinuousEpisode> EpisodeAt(const KheperaPose& pose, Rng& rng) const;
  /// The eight sensor values at `pose`, with noise drawn from rng (none when rng is null).
  Eigen::VectorXd Sense(const KheperaPose& pose, Rng* rng) const;
  /// Moves from `pose` with action a: the pose reached and whether the move collided (no slip
  /// when rng is null).
  KheperaPose Move(const KheperaPose& pose, ActionId a, Rng* rng, bool* collided) const;

 private:
  KheperaArena arena_;
  Options options_;
  ContinuousTestProtocol test_;
};

}  // namespace ggk
