#include "ggk/domains/khepera_arena.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/core/json_value.h"
#include "ggk/domains/arm_geometry.h"

namespace ggk {
namespace {

constexpr double kMaxSize = 1e5;
constexpr std::size_t kMaxFileBytes = 4u << 20;

Eigen::Vector2d ReadPoint(const JsonField& f, double width, double height) {
  const std::vector<JsonField> xy = f.List(2);
  if (xy.size() != 2) f.Fail(fmt::format("must be a point [x, y], not a list of {}", xy.size()));
  return {xy[0].Number(0.0, width), xy[1].Number(0.0, height)};
}

// t >= 0 where origin + t u meets segment (a, b), or infinity.
double RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& u, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double denominator = u.x() * e.y() - u.y() * e.x();
  if (std::abs(denominator) < 1e-15) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d w = a - origin;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denominator;
  const double along = (w.x() * u.y() - w.y() * u.x()) / denominator;
  if (t < 0.0 || along < 0.0 || along > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

KheperaArena::KheperaArena(std::string name, double width, double height,
                           std::vector<std::vector<Eigen::Vector2d>> obstacles)
    : name_(std::move(name)), width_(width), height_(height), obstacles_(std::move(obstacles)) {
  if (!(width > 0.0 && width <= kMaxSize && height > 0.0 && height <= kMaxSize)) {
    throw InvalidArgument(
        fmt::format("KheperaArena: size {} x {} mm is outside (0, {}]", width, height, kMaxSize));
  }
  const Eigen::Vector2d corners[4] = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  for (int k = 0; k < 4; ++k) segments_.emplace_back(corners[k], corners[(k + 1) % 4]);
  for (const auto& polygon : obstacles_) {
    if (polygon.size() < 3)
      throw InvalidArgument("KheperaArena: an obstacle has fewer than 3 corners");
    for (std::size_t k = 0; k < polygon.size(); ++k)
      segments_.emplace_back(polygon[k], polygon[(k + 1) % polygon.size()]);
  }
}

void KheperaArena::set_start(const KheperaPose& start) {
  start_ = start;
  has_start_ = true;
}

KheperaArena KheperaArena::FromFile(const std::string& path, double robot_radius) {
  if (CheckInputFile(path, "JSON arena file") > kMaxFileBytes) {
    throw ParseError(
        path, 0, 0,
        fmt::format("is larger than the {} bytes an arena file may have", kMaxFileBytes));
  }
  const JsonValue root = JsonValue::ParseFile(path);
  const JsonField f(root, path, "");
  f.RequireKeys({"name", "size", "obstacles", "start"});
  const std::string name = f.Required("name").String(256);
  const JsonField size = f.Required("size");
  const std::vector<JsonField> wh = size.List(2);
  if (wh.size() != 2) size.Fail("must be [width, height] in mm");
  const double width = wh[0].Number(0.0, kMaxSize);
  const double height = wh[1].Number(0.0, kMaxSize);
  if (!(width > 4 * robot_radius) || !(height > 4 * robot_radius)) {
    size.Fail(fmt::format("= [{}, {}] must exceed four robot radii ({} mm) on each side", width,
                          height, 4 * robot_radius));
  }
  std::vector<std::vector<Eigen::Vector2d>> obstacles;
  if (const auto list = f.Get("obstacles")) {
    for (const JsonField& o : list->List(0)) {
      o.RequireObject();
      const JsonField type = o.Required("type");
      const std::string& kind = type.String();
      if (kind == "box") {
        o.RequireKeys({"type", "min", "max"});
        const Eigen::Vector2d lo = ReadPoint(o.Required("min"), width, height);
        const Eigen::Vector2d hi = ReadPoint(o.Required("max"), width, height);
        if (!(hi.x() > lo.x() && hi.y() > lo.y()))
          o.Required("max").Fail("must be above and to the right of min");
        obstacles.push_back({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}});
      } else if (kind == "polygon") {
        o.RequireKeys({"type", "points"});
        const JsonField points = o.Required("points");
        const std::vector<JsonField> items = points.List(3);
        if (items.size() < 3 || items.size() > 10000)
          points.Fail(fmt::format("has {} points; a polygon needs 3 to 10000", items.size()));
        std::vector<Eigen::Vector2d> polygon;
        for (const JsonField& p : items) polygon.push_back(ReadPoint(p, width, height));
        obstacles.push_back(std::move(polygon));
      } else {
        type.Fail(
            fmt::format("= '{}' is not an obstacle type (known: box, polygon)", Printable(kind)));
      }
    }
  }
  KheperaArena arena(name, width, height, std::move(obstacles));
  if (const auto start = f.Get("start")) {
    start->RequireKeys({"x", "y", "heading_deg"});
    KheperaPose pose;
    pose.x = start->Required("x").Number(0.0, width);
    pose.y = start->Required("y").Number(0.0, height);
    pose.heading = start->Required("heading_deg").Number(-360.0, 360.0) * std::numbers::pi / 180.0;
    if (arena.DiscCollides({pose.x, pose.y}, robot_radius)) {
      start->Fail(
          fmt::format("= ({}, {}) is not free: a robot of radius {} mm there touches a wall "
                      "or an obstacle",
                      pose.x, pose.y, robot_radius));
    }
    arena.set_start(pose);
  }
  return arena;
}

double KheperaArena::RayDistance(const Eigen::Vector2d& origin, double angle,
                                 double max_range) const {
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segments_) best = std::min(best, RaySegment(origin, u, a, b));
  return best <= max_range ? best : std::numeric_limits<double>::infinity();
}

bool KheperaArena::DiscCollides(const Eigen::Vector2d& center, double radius) const {
  if (center.x() < radius || center.y() < radius || center.x() > width_ - radius ||
      center.y() > height_ - radius) {
    return true;
  }
  for (const auto& polygon : obstacles_) {
    if (PolygonContains(polygon, center)) return true;
  }
  for (std::size_t k = 4; k < segments_.size(); ++k) {
    if (PointSegmentDistance(center, segments_[k].first, segments_[k].second) < radius) return true;
  }
  return false;
}

}  // namespace ggk
