#pragma once
/// \file
/// Nearest-neighbour search over a fixed set of points in R^d (a k-d tree from nanoflann): the SOM
/// units' nearest-unit lookups, continuous GGK features and the kNN graph builder.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace ggk {

/// Immutable after construction; queries are const and safe from many threads. Results are
/// deterministic: the tree is built the same way from the same points, and among the candidates a
/// query finds, equally near points are ordered by index.
class PointIndex {
 public:
  using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// Indexes the rows of `points` (n x d, n >= 1, d >= 1, finite), which are copied.
  /// \throws InvalidArgument for an empty set or a non-finite coordinate.
  explicit PointIndex(PointMatrix points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  int size() const { return static_cast<int>(points_.rows()); }
  int dimension() const { return static_cast<int>(points_.cols()); }
  const PointMatrix& points() const { return points_; }

  /// The index of the point nearest to q (d components) and its Euclidean distance.
  std::pair<int, double> Nearest(const double* q) const;
  /// The k nearest points to q, as (index, squared distance), nearest first (ties: lower index).
  void KNearest(const double* q, int k, std::vector<std::pair<std::uint32_t, double>>* out) const;
  /// Nearest() for every row of `queries` (t x d): indices, and distances when `distances` is
  /// given. Parallel over rows with `num_threads` (0 = all hardware threads); results do not
  /// depend on it.
  std::vector<int> NearestAll(const PointMatrix& queries, Eigen::VectorXd* distances = nullptr,
                              int num_threads = 1) const;

 private:
  struct Tree;
  PointMatrix points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace ggk
