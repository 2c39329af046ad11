#include "ggk/graph/point_index.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

#include "ggk/core/error.h"
#include "ggk/core/parallel_for.h"

namespace ggk {
namespace {

// nanoflann's dataset adaptor over a row-major n x d matrix.
struct Rows {
  const PointIndex::PointMatrix* points;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(points->rows()); }
  double kdtree_get_pt(std::uint32_t i, std::size_t axis) const {
    return (*points)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(axis));
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, Rows, double, std::uint32_t>, Rows, -1, std::uint32_t>;

}  // namespace

struct PointIndex::Tree {
  Tree(const PointMatrix& points, int d)
      : rows{&points},
        index(static_cast<std::size_t>(d), rows, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  Rows rows;
  KdTree index;
};

PointIndex::PointIndex(PointMatrix points) : points_(std::move(points)) {
  if (points_.rows() < 1 || points_.cols() < 1)
    throw InvalidArgument("PointIndex: the point set is empty");
  if (!points_.allFinite()) throw InvalidArgument("PointIndex: a coordinate is not finite");
  tree_ = std::make_unique<Tree>(points_, dimension());
}

PointIndex::~PointIndex() = default;

void PointIndex::KNearest(const double* q, int k,
                          std::vector<std::pair<std::uint32_t, double>>* out) const {
  k = std::min(k, size());
  // One extra candidate lets ties at the k-th distance be resolved by index below.
  const int want = std::min(k + 1, size());
  std::vector<std::uint32_t> indices(static_cast<std::size_t>(want));
  std::vector<double> distances(static_cast<std::size_t>(want));
  nanoflann::KNNResultSet<double, std::uint32_t> result(static_cast<std::size_t>(want));
  result.init(indices.data(), distances.data());
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
  const std::size_t found = result.size();
  out->clear();
  for (std::size_t i = 0; i < found; ++i) out->emplace_back(indices[i], distances[i]);
  std::sort(out->begin(), out->end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  if (out->size() > static_cast<std::size_t>(k)) out->resize(static_cast<std::size_t>(k));
}

std::pair<int, double> PointIndex::Nearest(const double* q) const {
  // The hot path of every feature and policy evaluation: two candidates on the stack (no heap
  // allocation), the lower index among equally near ones, as KNearest orders them.
  std::uint32_t indices[2];
  double distances[2];
  const std::size_t want = size() > 1 ? 2 : 1;
  nanoflann::KNNResultSet<double, std::uint32_t> result(want);
  result.init(indices, distances);
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
  std::size_t best = 0;
  if (result.size() > 1 &&
      (distances[1] < distances[0] || (distances[1] == distances[0] && indices[1] < indices[0]))) {
    best = 1;
  }
  return {static_cast<int>(indices[best]), std::sqrt(distances[best])};
}

std::vector<int> PointIndex::NearestAll(const PointMatrix& queries, Eigen::VectorXd* distances,
                                        int num_threads) const {
  if (queries.cols() != points_.cols()) {
    throw InvalidArgument(fmt::format("PointIndex: queries have {} components, the points {}",
                                      queries.cols(), points_.cols()));
  }
  const auto t = static_cast<std::size_t>(queries.rows());
  std::vector<int> nearest(t);
  if (distances != nullptr) distances->resize(static_cast<Eigen::Index>(t));
  const auto run = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto [index, distance] = Nearest(queries.row(static_cast<Eigen::Index>(i)).data());
      nearest[i] = index;
      if (distances != nullptr) (*distances)[static_cast<Eigen::Index>(i)] = distance;
    }
  };
  ParallelFor(t, num_threads, run);
  return nearest;
}

}  // namespace ggk
