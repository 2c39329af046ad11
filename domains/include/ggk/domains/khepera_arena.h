#pragma once
/// \file
/// A Khepera arena: a walled rectangular box with polygon obstacles, in millimetres, read from a
/// JSON file (data/khepera/, docs/khepera.md), and the geometry the simulator needs: ray casting
/// for the infra-red sensors and collision tests for the round robot.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ggk {

/// A robot pose: position in mm and heading in radians (0 along +x, counter-clockwise).
struct KheperaPose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

class KheperaArena {
 public:
  /// Reads an arena file:
  /// `{"name": S, "size": [W, H], "obstacles": [OBSTACLE...], "start": {"x": X, "y": Y,
  /// "heading_deg": A}}` with OBSTACLE `{"type": "box", "min": [x, y], "max": [x, y]}` or
  /// `{"type": "polygon", "points": [[x, y], ...]}`; the box [0, W] x [0, H] is walled. `start`
  /// (the test start) is optional.
  /// \throws ParseError with file:line:column and the field for every bad value (sizes in
  ///   (0, 1e5] mm, points inside the box, a start that is not free for a robot of radius
  ///   `robot_radius`).
  static KheperaArena FromFile(const std::string& path, double robot_radius);
  /// An arena from its parts (tests, generated arenas); obstacles are polygons, corners in order.
  KheperaArena(std::string name, double width, double height,
               std::vector<std::vector<Eigen::Vector2d>> obstacles);

  const std::string& name() const { return name_; }
  double width() const { return width_; }
  double height() const { return height_; }
  const std::vector<std::vector<Eigen::Vector2d>>& obstacles() const { return obstacles_; }
  bool has_start() const { return has_start_; }
  const KheperaPose& start() const { return start_; }
  void set_start(const KheperaPose& start);

  /// Distance along the ray from `origin` in direction `angle` (radians) to the first wall or
  /// obstacle edge, or +infinity when none is within max_range.
  double RayDistance(const Eigen::Vector2d& origin, double angle, double max_range) const;
  /// Whether a disc of `radius` at `center` touches a wall or an obstacle (or lies outside).
  bool DiscCollides(const Eigen::Vector2d& center, double radius) const;

 private:
  std::string name_;
  double width_;
  double height_;
  std::vector<std::vector<Eigen::Vector2d>> obstacles_;
  /// Every wall and obstacle edge as a segment (a, b).
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments_;
  bool has_start_ = false;
  KheperaPose start_;
};

}  // namespace ggk
