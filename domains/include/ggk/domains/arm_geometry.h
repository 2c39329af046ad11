#pragma once
/// \file
/// The planar two-link arm of paper section 6.1: kinematics and collision tests (docs/arm.md).

#include <Eigen/Core>
#include <vector>

namespace ggk {

/// An obstacle in the arm's workspace: a disc or a simple polygon (vertices in order, either
/// orientation; the interior counts).
struct ArmObstacle {
  enum class Shape { kDisc, kPolygon };
  Shape shape = Shape::kDisc;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< kDisc
  double radius = 0.0;                               ///< kDisc
  std::vector<Eigen::Vector2d> points;               ///< kPolygon, at least 3
};

/// Where the joints are: base (shoulder), elbow and hand (end-effector).
struct ArmPose {
  Eigen::Vector2d base;
  Eigen::Vector2d elbow;
  Eigen::Vector2d hand;
};

/// The arm and its workspace. Angles are in degrees: theta1 is the shoulder angle from the
/// workspace's x axis, theta2 the elbow angle relative to the first link (0 = straight arm),
/// both counter-clockwise.
struct ArmGeometry {
  double link1 = 1.0;
  double link2 = 1.0;
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  /// Links are segments widened by half this on each side; 0 = ideal segments.
  double link_thickness = 0.0;
  std::vector<ArmObstacle> obstacles;
  Eigen::Vector2d object_center = Eigen::Vector2d::Zero();
  double object_radius = 0.1;

  /// Forward kinematics: elbow = base + l1 (cos t1, sin t1), hand = elbow + l2 (cos(t1 + t2),
  /// sin(t1 + t2)).
  ArmPose Pose(double theta1_deg, double theta2_deg) const;
  /// Whether a link at these angles meets an obstacle (touching counts): its distance to the
  /// obstacle is at most link_thickness / 2.
  bool Collides(double theta1_deg, double theta2_deg) const;
  /// Whether the hand touches the object: |hand - object_center| <= object_radius.
  bool Touches(double theta1_deg, double theta2_deg) const;
};

/// Distance from point p to the segment [a, b].
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);
/// Distance between the segments [a, b] and [c, d] (0 when they cross or touch).
double SegmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& c, const Eigen::Vector2d& d);
/// Whether p lies inside or on the boundary of the polygon.
bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
/// Distance from the segment [a, b] to the obstacle (0 when they intersect).
double SegmentObstacleDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const ArmObstacle& obstacle);

}  // namespace ggk
