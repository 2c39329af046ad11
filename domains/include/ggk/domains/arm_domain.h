#pragma once
/// \file
/// The two-joint robot arm of paper section 6.1 as a Domain, read from a JSON geometry file
/// (docs/arm.md gives the format and the reconstruction in data/arm/paper.json).

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ggk/domains/arm_geometry.h"
#include "ggk/domains/deterministic_domain.h"

namespace ggk {

/// A planar two-link arm whose states are the collision-free joint-angle pairs of a grid.
///
/// The grid is theta1 = theta1_min + i step (i = 0 .. (theta1_max - theta1_min) / step), the
/// same for theta2; a configuration is a state when no link meets an obstacle. States are
/// numbered theta1-major (theta1 ascending, then theta2 ascending). Actions: shoulder+ (0),
/// shoulder- (1), elbow+ (2), elbow- (3), each one step on one joint; an action is disallowed when
/// it leaves the joint range, ends in a collision, or (check_sweep) collides at an intermediate
/// angle, checked every sweep_step_deg. Goals are the states whose hand touches the object;
/// rewards and goal conventions are DeterministicDomain's.
class JsonValue;

class ArmDomain : public DeterministicDomain {
 public:
  static constexpr ActionId kShoulderPlus = 0;
  static constexpr ActionId kShoulderMinus = 1;
  static constexpr ActionId kElbowPlus = 2;
  static constexpr ActionId kElbowMinus = 3;
  static constexpr int kNumActions = 4;
  /// Largest joint-angle grid accepted (configurations before collision checks).
  static constexpr long long kMaxConfigurations = 4'000'000;
  /// Largest geometry file read, in bytes.
  static constexpr std::uintmax_t kMaxFileBytes = 1u << 20;

  struct Options {
    /// How goals are modelled (RECON default, as for mazes).
    GoalConvention goal_convention = GoalConvention::kAbsorbing;
  };

  /// The joint range and grid of one joint, in degrees.
  struct JointRange {
    double min = 0.0;
    double max = 0.0;
    /// Number of grid angles: (max - min) / step + 1.
    int count = 0;
  };

  /// Reads a geometry file. \throws ParseError naming the file, line:column and field for every
  ///   rule a field breaks (types, ranges, unknown keys, a start or path example that is not a
  ///   free configuration or is a goal, no goal configuration at all).
  static ArmDomain FromFile(const std::string& path, const Options& options);
  /// Parses geometry JSON; `source` names it in messages.
  static ArmDomain FromString(std::string_view text, const std::string& source,
                              const Options& options);

  // Domain interface.
  std::string name() const override { return name_; }
  int coordinate_dimension() const override { return 2; }
  std::vector<std::string> CoordinateNames() const override { return {"theta1", "theta2"}; }
  /// (theta1, theta2) in degrees.
  Eigen::VectorXd Coordinates(StateId s) const override;
  double coordinate_unit() const override { return step_deg_; }
  /// elbow_x, elbow_y, hand_x, hand_y.
  std::vector<std::string> DescriptionNames() const override;
  std::vector<double> Describe(StateId s) const override;
  const TestProtocol* test_protocol() const override { return &test_; }

  const ArmGeometry& geometry() const { return geometry_; }
  const JointRange& theta1() const { return theta1_; }
  const JointRange& theta2() const { return theta2_; }
  double step_deg() const { return step_deg_; }
  bool check_sweep() const { return check_sweep_; }
  double sweep_step_deg() const { return sweep_step_deg_; }
  /// Grid indices (i1, i2) of state s.
  int index1(StateId s) const { return index1_[s]; }
  int index2(StateId s) const { return index2_[s]; }
  /// The state at grid indices (i1, i2), or -1 when that configuration collides or is off-grid.
  StateId StateAtIndex(int i1, int i2) const;
  /// The state at angles (degrees) that lie on the grid, or -1.
  StateId StateAt(double theta1_deg, double theta2_deg) const;
  /// Configurations of the grid that collide with an obstacle.
  int num_colliding() const { return theta1_.count * theta2_.count - num_states(); }
  /// Named example states of the file's "path_examples" (the paper's A and B), in file order.
  std::span<const std::pair<std::string, StateId>> path_examples() const override {
    return path_examples_;
  }

 private:
  ArmDomain() = default;
  static ArmDomain FromJson(const JsonValue& root, const std::string& source,
                            const Options& options);

  std::string name_;
  ArmGeometry geometry_;
  JointRange theta1_;
  JointRange theta2_;
  double step_deg_ = 5.0;
  bool check_sweep_ = true;
  double sweep_step_deg_ = 1.0;
  std::vector<StateId> state_at_;  // i1 * theta2.count + i2 -> state or -1
  std::vector<int> index1_;
  std::vector<int> index2_;
  TestProtocol test_;
  std::vector<std::pair<std::string, StateId>> path_examples_;
};

}  // namespace ggk
