#include "ggk/domains/pinball.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/domains/arm_geometry.h"

namespace ggk {
namespace {

constexpr std::uintmax_t kMaxFileBytes = 1u << 20;

// The effect of each action on (xdot, ydot), in rlpy's order.
constexpr std::array<std::array<double, 2>, 5> kEffects = {
    {{1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}}};

struct Token {
  std::string text;
  int column;
};

std::vector<Token> Tokens(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

// Whether p lies inside the polygon (even-odd rule).
bool Inside(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

Pinball Pinball::FromFile(const std::string& path) {
  if (CheckInputFile(path, "pinball configuration") > kMaxFileBytes) {
    throw ParseError(
        path, 0, 0,
        fmt::format("is larger than the {} bytes a configuration may have", kMaxFileBytes));
  }
  std::ifstream in(path);
  Layout layout;
  layout.starts.clear();
  bool have_ball = false, have_target = false;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<Token> tokens = Tokens(line);
    if (tokens.empty() || tokens[0].text[0] == '#') continue;
    const auto fail = [&](const Token& t, const std::string& message) {
      throw ParseError(path, number, t.column, message);
    };
    const auto value = [&](std::size_t i, double min, double max) {
      if (i >= tokens.size())
        fail(tokens.back(), fmt::format("'{}' needs more numbers", tokens[0].text));
      double v = 0.0;
      const std::string& text = tokens[i].text;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        fail(tokens[i], fmt::format("'{}' is not a finite number", Printable(text)));
      if (v < min || v > max)
        fail(tokens[i], fmt::format("{} must be from {} to {}", text, min, max));
      return v;
    };
    const auto count = [&](std::size_t n) {
      if (tokens.size() != n + 1) {
        fail(tokens[0], fmt::format("'{}' takes {} number{}, this line has {}", tokens[0].text, n,
                                    n == 1 ? "" : "s", tokens.size() - 1));
      }
    };
    const std::string& item = tokens[0].text;
    if (item == "ball") {
      count(1);
      layout.ball_radius = value(1, 1e-6, 0.5);
      have_ball = true;
    } else if (item == "target") {
      count(3);
      layout.target = Eigen::Vector2d(value(1, 0.0, 1.0), value(2, 0.0, 1.0));
      layout.target_radius = value(3, 1e-6, 1.0);
      have_target = true;
    } else if (item == "start") {
      if (tokens.size() < 3 || tokens.size() % 2 == 0)
        fail(tokens[0], "'start' takes pairs of numbers X Y");
      for (std::size_t i = 1; i + 1 < tokens.size(); i += 2)
        layout.starts.emplace_back(value(i, 0.0, 1.0), value(i + 1, 0.0, 1.0));
    } else if (item == "polygon") {
      if (tokens.size() < 7 || tokens.size() % 2 == 0)
        fail(tokens[0], "'polygon' takes at least three corners X Y");
      std::vector<Eigen::Vector2d> corners;
      for (std::size_t i = 1; i + 1 < tokens.size(); i += 2)
        corners.emplace_back(value(i, 0.0, 1.0), value(i + 1, 0.0, 1.0));
      layout.obstacles.push_back(std::move(corners));
    } else {
      fail(tokens[0], fmt::format("'{}' is not an item of a pinball configuration (ball, target, "
                                  "start, polygon)",
                                  Printable(item)));
    }
  }
  if (!have_ball || !have_target || layout.starts.empty()) {
    throw ParseError(path, number + 1, 1,
                     "a pinball configuration needs a 'ball', a 'target' and a 'start' line");
  }
  try {
    return Pinball(std::move(layout), std::filesystem::path(path).stem().string());
  } catch (const InvalidArgument& e) {
    throw ParseError(path, 0, 0, e.what());
  }
}

Pinball::Pinball(Layout layout, std::string name)
    : StateSpaceDomain(ContinuousTestProtocol{kTestSteps, 1, ContinuousTestScore::kRewardSum}),
      layout_(std::move(layout)),
      name_(std::move(name)) {
  if (layout_.starts.empty()) throw InvalidArgument("pinball: no start");
  for (const auto& polygon : layout_.obstacles) {
    std::array<double, 4> box = {1e300, 1e300, -1e300, -1e300};
    for (const Eigen::Vector2d& c : polygon) {
      box = {std::min(box[0], c[0]), std::min(box[1], c[1]), std::max(box[2], c[0]),
             std::max(box[3], c[1])};
    }
    boxes_.push_back(box);
  }
  for (const Eigen::Vector2d& start : layout_.starts) {
    for (const auto& polygon : layout_.obstacles) {
      if (Inside(start, polygon)) {
        throw InvalidArgument(
            fmt::format("pinball: the start ({}, {}) lies inside an obstacle", start[0], start[1]));
      }
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        if (PointSegmentDistance(start, polygon[k], polygon[(k + 1) % polygon.size()]) <
            layout_.ball_radius) {
          throw InvalidArgument(fmt::format(
              "pinball: the ball at the start ({}, {}) touches an obstacle", start[0], start[1]));
        }
      }
    }
  }
}

std::string Pinball::settings() const {
  std::string out = fmt::format("ball={} target={},{},{}", layout_.ball_radius, layout_.target[0],
                                layout_.target[1], layout_.target_radius);
  for (const auto& polygon : layout_.obstacles) {
    out += " polygon=";
    for (std::size_t k = 0; k < polygon.size(); ++k)
      out += fmt::format("{}{};{}", k > 0 ? ";" : "", polygon[k][0], polygon[k][1]);
  }
  return out;
}

std::string Pinball::ActionName(ActionId a) const {
  static constexpr std::array<const char*, 5> kNames = {"xdot+", "ydot-", "xdot-", "ydot+", "none"};
  if (a < 0 || a >= 5) throw InvalidArgument(fmt::format("pinball: no action {}", a));
  return kNames[static_cast<std::size_t>(a)];
}

bool Pinball::IsTerminal(const Eigen::VectorXd& s) const {
  return (Eigen::Vector2d(s[0], s[1]) - layout_.target).norm() < layout_.target_radius;
}

Eigen::VectorXd Pinball::SampleStart(Rng& rng) const {
  const Eigen::Vector2d& p = layout_.starts[rng.UniformInt(layout_.starts.size())];
  return Eigen::Vector4d(p[0], p[1], 0.0, 0.0);
}

Eigen::VectorXd Pinball::TestStart(Rng& /*rng*/) const {
  const Eigen::Vector2d& p = layout_.starts.front();
  return Eigen::Vector4d(p[0], p[1], 0.0, 0.0);
}

ContinuousTransition Pinball::Deterministic(const Eigen::VectorXd& s, ActionId a) const {
  CheckStep(s, a);
  const double r = layout_.ball_radius;
  Eigen::Vector2d p(s[0], s[1]);
  Eigen::Vector2d v(
      std::clamp(s[2] + kImpulse * kEffects[static_cast<std::size_t>(a)][0], -1.0, 1.0),
      std::clamp(s[3] + kImpulse * kEffects[static_cast<std::size_t>(a)][1], -1.0, 1.0));
  ContinuousTransition t;
  t.reward = a == 4 ? kStepReward : kThrustReward;
  for (int k = 0; k < kSubsteps; ++k) {
    p += v * r / kSubsteps;
    // The edges the ball touches, and the normal from the nearest point of the first one.
    int touched = 0;
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    for (std::size_t o = 0; o < layout_.obstacles.size(); ++o) {
      const std::array<double, 4>& box = boxes_[o];
      if (p[0] + r < box[0] || p[0] - r > box[2] || p[1] + r < box[1] || p[1] - r > box[3])
        continue;
      const std::vector<Eigen::Vector2d>& polygon = layout_.obstacles[o];
      for (std::size_t e = 0; e < polygon.size(); ++e) {
        const Eigen::Vector2d& u = polygon[e];
        const Eigen::Vector2d& w = polygon[(e + 1) % polygon.size()];
        if (PointSegmentDistance(p, u, w) >= r) continue;
        if (++touched == 1) {
          const Eigen::Vector2d uw = w - u;
          const double f = std::clamp((p - u).dot(uw) / uw.squaredNorm(), 0.0, 1.0);
          const Eigen::Vector2d away = p - (u + f * uw);
          normal = away.norm() > 0.0 ? Eigen::Vector2d(away.normalized())
                                     : Eigen::Vector2d(-uw[1], uw[0]).normalized();
        }
      }
    }
    if (touched == 1 && v.dot(normal) < 0.0) {
      v -= 2.0 * v.dot(normal) * normal;
    } else if (touched > 1) {
      v = -v;
    }
    if ((p - layout_.target).norm() < layout_.target_radius) {
      t.next = Eigen::Vector4d(p[0], p[1], v[0], v[1]);
      t.reward = kGoalReward;
      t.terminal = true;
      return t;
    }
  }
  v *= kDrag;
  p = p.cwiseMax(0.0).cwiseMin(1.0);
  t.next = Eigen::Vector4d(p[0], p[1], v[0], v[1]);
  return t;
}

ContinuousTransition Pinball::StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& /*rng*/) const {
  return Deterministic(s, a);
}

std::vector<WeightedTransition> Pinball::Outcomes(const Eigen::VectorXd& s, ActionId a) const {
  return {WeightedTransition{1.0, Deterministic(s, a)}};
}

}  // namespace ggk
