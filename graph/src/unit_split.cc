#include "ggk/graph/unit_split.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "ggk/core/error.h"

namespace ggk {
namespace {

using PointMatrix = PointIndex::PointMatrix;

// The plane normal . x = offset that splits one unit, and the mean distance of each side's
// states to it.
struct Plane {
  Eigen::VectorXd normal;
  double offset = 0.0;
  double near = 0.0;  // transitions near it (the evidence)
  double mean_below = 0.0;
  double mean_above = 0.0;
};

std::vector<Eigen::VectorXd> Normals(int d, int orientations) {
  std::vector<Eigen::VectorXd> normals;
  for (int i = 0; i < d; ++i) normals.push_back(Eigen::VectorXd::Unit(d, i));
  if (d > 3) return normals;
  for (int i = 0; i < d; ++i) {
    for (int j = i + 1; j < d; ++j) {
      for (int k = 1; k < orientations; ++k) {
        if (2 * k == orientations) continue;  // the axis j, already there
        const double angle = std::numbers::pi * k / orientations;
        Eigen::VectorXd n = Eigen::VectorXd::Zero(d);
        n[i] = std::cos(angle);
        n[j] = std::sin(angle);
        normals.push_back(n);
      }
    }
  }
  return normals;
}

// One unit's states (`points`) and the transitions with an end in it (`a` -> `b`, rows): the
// plane with the most near transitions among those no transition crosses, if any.
std::optional<Plane> FindPlane(
    const std::vector<Eigen::VectorXd>& points,
    const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& moves,
    const std::vector<Eigen::VectorXd>& normals, double step, const UnitSplitOptions& o) {
  const auto n = static_cast<int>(points.size());
  const int side = std::max(o.min_side_points, static_cast<int>(std::ceil(o.min_side_share * n)));
  if (n < 2 * side || !(step > 0.0)) return std::nullopt;
  std::optional<Plane> best;
  std::vector<double> z(static_cast<std::size_t>(n));
  std::vector<double> za(moves.size());
  std::vector<double> zb(moves.size());
  for (const Eigen::VectorXd& normal : normals) {
    for (int i = 0; i < n; ++i) z[static_cast<std::size_t>(i)] = normal.dot(points[i]);
    for (std::size_t m = 0; m < moves.size(); ++m) {
      za[m] = normal.dot(moves[m].first);
      zb[m] = normal.dot(moves[m].second);
    }
    std::vector<double> sorted = z;
    std::sort(sorted.begin(), sorted.end());
    // Offsets between the side-th and the (n - side)-th state: every gap, or evenly spaced ranks.
    const int gaps = n - 2 * side + 1;
    const int tried = std::min(gaps, o.offsets);
    for (int q = 0; q < tried; ++q) {
      const int rank =
          side - 1 +
          (tried == gaps
               ? q
               : static_cast<int>(std::lround(static_cast<double>(q) * (gaps - 1) / (tried - 1))));
      const double c = 0.5 * (sorted[static_cast<std::size_t>(rank)] +
                              sorted[static_cast<std::size_t>(rank + 1)]);
      if (!(sorted[static_cast<std::size_t>(rank)] < c &&
            c < sorted[static_cast<std::size_t>(rank + 1)]))
        continue;
      int near = 0;
      int crossing = 0;
      for (std::size_t m = 0; m < moves.size(); ++m) {
        const double da = za[m] - c;
        const double db = zb[m] - c;
        if (std::abs(da) <= step || std::abs(db) <= step) ++near;
        if ((da < 0.0) != (db < 0.0)) ++crossing;
      }
      if (near < o.min_near || crossing > o.max_crossing_share * near) continue;
      if (best && near <= best->near) continue;
      Plane plane;
      plane.normal = normal;
      plane.offset = c;
      plane.near = near;
      int below = 0;
      for (double value : z) {
        if (value < c) {
          plane.mean_below += c - value;
          ++below;
        } else {
          plane.mean_above += value - c;
        }
      }
      plane.mean_below /= std::max(1, below);
      plane.mean_above /= std::max(1, n - below);
      best = plane;
    }
  }
  return best;
}

}  // namespace

UnitSplit SplitStraddlingUnits(const PointMatrix& units, const PointMatrix& states,
                               const PointMatrix& next_states, const std::vector<int>& from,
                               const std::vector<int>& to, const UnitSplitOptions& options) {
  const auto k = static_cast<int>(units.rows());
  const auto d = static_cast<int>(units.cols());
  const auto t = static_cast<std::size_t>(states.rows());
  GGK_CHECK(next_states.rows() == states.rows() && from.size() == t && to.size() == t &&
            states.cols() == d && next_states.cols() == d);
  // The median length of a move: how close to a plane counts as near.
  std::vector<double> lengths;
  for (std::size_t i = 0; i < t; ++i) {
    const double l =
        (next_states.row(static_cast<Eigen::Index>(i)) - states.row(static_cast<Eigen::Index>(i)))
            .norm();
    if (l > 0.0) lengths.push_back(l);
  }
  UnitSplit result;
  if (lengths.empty()) {
    result.units = units;
    for (int u = 0; u < k; ++u) result.parent.push_back(u);
    return result;
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  const double step = lengths[lengths.size() / 2];
  const std::vector<Eigen::VectorXd> normals = Normals(d, options.orientations);

  // Each unit's states and the moves with an end in it.
  std::vector<std::vector<Eigen::VectorXd>> points(static_cast<std::size_t>(k));
  std::vector<std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>> moves(
      static_cast<std::size_t>(k));
  for (std::size_t i = 0; i < t; ++i) {
    const Eigen::VectorXd s = states.row(static_cast<Eigen::Index>(i)).transpose();
    const Eigen::VectorXd s2 = next_states.row(static_cast<Eigen::Index>(i)).transpose();
    const auto u = static_cast<std::size_t>(from[i]);
    const auto v = static_cast<std::size_t>(to[i]);
    GGK_CHECK(from[i] >= 0 && from[i] < k && to[i] >= 0 && to[i] < k);
    points[u].push_back(s);
    points[v].push_back(s2);
    moves[u].push_back({s, s2});
    if (v != u) moves[v].push_back({s, s2});
  }
  // A work list of (unit vector, its states, its moves, parent, rounds left).
  struct Part {
    Eigen::VectorXd vector;
    std::vector<Eigen::VectorXd> points;
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> moves;
    int parent;
    int rounds;
  };
  std::vector<Part> done;
  std::vector<Part> pending;
  for (int u = 0; u < k; ++u) {
    pending.push_back({units.row(u).transpose(), std::move(points[static_cast<std::size_t>(u)]),
                       std::move(moves[static_cast<std::size_t>(u)]), u, options.rounds});
  }
  std::vector<Part> extra;
  for (std::size_t next = 0; next < pending.size(); ++next) {
    Part part = std::move(pending[next]);
    std::optional<Plane> plane;
    if (part.rounds > 0) plane = FindPlane(part.points, part.moves, normals, step, options);
    if (!plane) {
      (part.parent >= 0 && next < static_cast<std::size_t>(k) ? done : extra)
          .push_back(std::move(part));
      continue;
    }
    ++result.splits;
    SplitRecord record;
    record.unit = part.parent;
    record.normal = plane->normal;
    record.offset = plane->offset;
    record.near = static_cast<int>(plane->near);
    // The two new vectors: the unit's foot on the plane, moved to each side by the mean distance
    // of that side's states; their bisector is the plane.
    const double gap = 0.5 * (plane->mean_below + plane->mean_above);
    const Eigen::VectorXd foot =
        part.vector - (plane->normal.dot(part.vector) - plane->offset) * plane->normal;
    Part below{foot - gap * plane->normal, {}, {}, part.parent, part.rounds - 1};
    Part above{foot + gap * plane->normal, {}, {}, part.parent, part.rounds - 1};
    for (const Eigen::VectorXd& p : part.points)
      (plane->normal.dot(p) < plane->offset ? below : above).points.push_back(p);
    for (const auto& m : part.moves) {
      const bool a_below = plane->normal.dot(m.first) < plane->offset;
      const bool b_below = plane->normal.dot(m.second) < plane->offset;
      if (a_below || b_below) below.moves.push_back(m);
      if (!a_below || !b_below) above.moves.push_back(m);
    }
    record.below = static_cast<int>(below.points.size());
    record.above = static_cast<int>(above.points.size());
    result.records.push_back(std::move(record));
    pending.push_back(std::move(below));
    pending.push_back(std::move(above));
  }
  // Untouched units keep their order; the parts of split ones follow.
  result.units.resize(static_cast<Eigen::Index>(done.size() + extra.size()), d);
  Eigen::Index row = 0;
  for (const std::vector<Part>* list : {&done, &extra}) {
    for (const Part& p : *list) {
      result.units.row(row++) = p.vector.transpose();
      result.parent.push_back(p.parent);
    }
  }
  return result;
}

}  // namespace ggk
