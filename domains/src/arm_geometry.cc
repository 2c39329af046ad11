#include "ggk/domains/arm_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ggk {
namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Orientation of (a, b, c): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
double Orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return Cross(b - a, c - a);
}

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = Orient(c, d, a);
  const double d2 = Orient(c, d, b);
  const double d3 = Orient(a, b, c);
  const double d4 = Orient(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double SegmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  if (SegmentsCross(a, b, c, d)) return 0.0;
  // Otherwise the closest pair has an endpoint of one segment (touching gives distance 0 here).
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                   PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)});
}

bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& u = polygon[i];
    const Eigen::Vector2d& v = polygon[j];
    if (PointSegmentDistance(p, u, v) == 0.0) return true;  // on the boundary
    if ((u.y() > p.y()) != (v.y() > p.y())) {
      const double x = u.x() + (p.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double SegmentObstacleDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const ArmObstacle& obstacle) {
  if (obstacle.shape == ArmObstacle::Shape::kDisc) {
    return std::max(0.0, PointSegmentDistance(obstacle.center, a, b) - obstacle.radius);
  }
  const auto& poly = obstacle.points;
  if (PolygonContains(poly, a) || PolygonContains(poly, b)) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    best = std::min(best, SegmentSegmentDistance(a, b, poly[j], poly[i]));
  }
  return best;
}

ArmPose ArmGeometry::Pose(double theta1_deg, double theta2_deg) const {
  const double t1 = Radians(theta1_deg);
  const double t12 = Radians(theta1_deg + theta2_deg);
  ArmPose pose;
  pose.base = base;
  pose.elbow = base + link1 * Eigen::Vector2d(std::cos(t1), std::sin(t1));
  pose.hand = pose.elbow + link2 * Eigen::Vector2d(std::cos(t12), std::sin(t12));
  return pose;
}

bool ArmGeometry::Collides(double theta1_deg, double theta2_deg) const {
  const ArmPose pose = Pose(theta1_deg, theta2_deg);
  const double clearance = link_thickness / 2.0;
  for (const ArmObstacle& obstacle : obstacles) {
    if (SegmentObstacleDistance(pose.base, pose.elbow, obstacle) <= clearance) return true;
    if (SegmentObstacleDistance(pose.elbow, pose.hand, obstacle) <= clearance) return true;
  }
  return false;
}

bool ArmGeometry::Touches(double theta1_deg, double theta2_deg) const {
  return (Pose(theta1_deg, theta2_deg).hand - object_center).norm() <= object_radius;
}

}  // namespace ggk
