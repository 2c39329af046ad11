#include "ggk/graph/discretization.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>

#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"

namespace ggk {
namespace {

using PointMatrix = PointIndex::PointMatrix;

// SOM batch training (Kohonen 1995, the batch map): each epoch assigns every sample to its
// nearest unit, then sets unit j to the neighbourhood-weighted mean of the samples,
// sum_u h(j, u) S_u / sum_u h(j, u) n_u with S_u, n_u the sum and count of unit u's samples and
// h a Gaussian of the grid distance. Sums run in sample order, so results do not depend on
// threads.
Discretization TrainSom(const PointMatrix& data, const Eigen::VectorXd& w,
                        const DiscretizationOptions& o) {
  const auto n = static_cast<Eigen::Index>(data.rows());
  const auto d = static_cast<Eigen::Index>(data.cols());
  std::array<int, 2> grid = {o.rows, o.columns};
  const double total = w.sum();
  if (grid[0] == 0) grid = DefaultSomGrid(static_cast<std::size_t>(std::llround(total)), o.aspect);
  const int rows = grid[0];
  const int columns = grid[1];
  const int k = rows * columns;
  if (k > n) {
    throw InvalidArgument(fmt::format(
        "SOM: {} x {} = {} units is more than the {} distinct samples", rows, columns, k, n));
  }
  // Linear initialisation on the plane of the two leading principal components, spanning
  // +-2 standard deviations (the SOM Toolbox's lininit): deterministic and already ordered.
  const Eigen::RowVectorXd mean = (w.transpose() * data) / total;
  const Eigen::MatrixXd centered = data.rowwise() - mean;
  const Eigen::MatrixXd covariance =
      centered.transpose() * w.asDiagonal() * centered / std::max(1.0, total - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  const Eigen::VectorXd values = eigen.eigenvalues();
  const Eigen::MatrixXd vectors = eigen.eigenvectors();
  const Eigen::VectorXd axis_rows = vectors.col(d - 1) * std::sqrt(std::max(0.0, values[d - 1]));
  const Eigen::VectorXd axis_columns =
      d > 1 ? Eigen::VectorXd(vectors.col(d - 2) * std::sqrt(std::max(0.0, values[d - 2])))
            : Eigen::VectorXd::Zero(d);
  Discretization result;
  result.method = DiscretizationMethod::kSom;
  result.rows = rows;
  result.columns = columns;
  result.units.resize(k, d);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const double a = rows > 1 ? 4.0 * r / (rows - 1) - 2.0 : 0.0;
      const double b = columns > 1 ? 4.0 * c / (columns - 1) - 2.0 : 0.0;
      result.units.row(r * columns + c) =
          mean + a * axis_rows.transpose() + b * axis_columns.transpose();
    }
  }
  const double r0 =
      o.initial_radius > 0 ? o.initial_radius : std::max(1.0, std::max(rows, columns) / 4.0);
  const double r1 = std::min(o.final_radius, r0);
  Eigen::MatrixXd sums(k, d);
  Eigen::VectorXd counts(k);
  PointMatrix next(k, d);
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    const double radius =
        o.epochs == 1 ? r1 : r0 * std::pow(r1 / r0, static_cast<double>(epoch) / (o.epochs - 1));
    const PointIndex index(result.units);
    const std::vector<int> nearest = index.NearestAll(data, nullptr, o.num_threads);
    sums.setZero();
    counts.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(nearest[static_cast<std::size_t>(i)]) += w[i] * data.row(i);
      counts[nearest[static_cast<std::size_t>(i)]] += w[i];
    }
    // The neighbourhood is separable on the grid, h((r, c), (r', c')) = g(r - r') g(c - c'), so
    // the weighted sums over all units are Gr M Gc for each channel M (a rows x columns grid of
    // one coordinate's sums, or of the counts): O(k (rows + columns) d) instead of O(k^2 d).
    const auto gaussian = [&](int size) {
      Eigen::MatrixXd g(size, size);
      for (int x = 0; x < size; ++x) {
        for (int y = 0; y < size; ++y)
          g(x, y) = std::exp(-static_cast<double>((x - y) * (x - y)) / (2.0 * radius * radius));
      }
      return g;
    };
    const Eigen::MatrixXd gr = gaussian(rows);
    const Eigen::MatrixXd gc = gaussian(columns);
    const auto smooth = [&](const auto& channel) {
      Eigen::MatrixXd cells(rows, columns);
      for (int j = 0; j < k; ++j) cells(j / columns, j % columns) = channel(j);
      return Eigen::MatrixXd(gr * cells * gc);
    };
    const Eigen::MatrixXd denominator = smooth([&](int j) { return counts[j]; });
    for (Eigen::Index x = 0; x < d; ++x) {
      const Eigen::MatrixXd numerator = smooth([&](int j) { return sums(j, x); });
      for (int j = 0; j < k; ++j) {
        const double den = denominator(j / columns, j % columns);
        next(j, x) = den > 1e-300 ? numerator(j / columns, j % columns) / den : result.units(j, x);
      }
    }
    result.units = next;
    ++result.iterations;
  }
  // Fit: quantisation error, and topographic error from the two nearest units.
  const PointIndex index(result.units);
  std::vector<std::pair<std::uint32_t, double>> best;
  double error = 0.0;
  double broken = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    index.KNearest(data.row(i).data(), 2, &best);
    error += w[i] * std::sqrt(best[0].second);
    if (best.size() > 1) {
      const int a = static_cast<int>(best[0].first);
      const int b = static_cast<int>(best[1].first);
      const int grid_distance =
          std::abs(a / columns - b / columns) + std::abs(a % columns - b % columns);
      if (grid_distance != 1) broken += w[i];
    }
  }
  result.quantization_error = error / total;
  result.topographic_error = broken / total;
  return result;
}

// Lloyd's k-means after k-means++ seeding (Arthur & Vassilvitskii 2007).
Discretization TrainKMeans(const PointMatrix& data, const Eigen::VectorXd& w,
                           const DiscretizationOptions& o) {
  const auto n = static_cast<Eigen::Index>(data.rows());
  const auto d = static_cast<Eigen::Index>(data.cols());
  const int k =
      o.clusters > 0 ? o.clusters : static_cast<int>(std::round(5.0 * std::sqrt(w.sum())));
  if (k > n) {
    throw InvalidArgument(
        fmt::format("k-means: {} clusters is more than the {} distinct samples", k, n));
  }
  Rng rng = Rng::ForStream(o.seed, o.trial, StreamPurpose::kDiscretization);
  Discretization result;
  result.method = DiscretizationMethod::kKMeans;
  result.rows = 1;
  result.columns = k;
  result.units.resize(k, d);
  Eigen::VectorXd nearest2 = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  Eigen::Index first = static_cast<Eigen::Index>(rng.UniformInt(static_cast<std::uint64_t>(n)));
  result.units.row(0) = data.row(first);
  for (int j = 1; j < k; ++j) {
    double total = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      nearest2[i] = std::min(nearest2[i], (data.row(i) - result.units.row(j - 1)).squaredNorm());
      total += w[i] * nearest2[i];
    }
    Eigen::Index pick = n - 1;
    if (total > 0.0) {
      double target = rng.UniformDouble() * total;
      for (Eigen::Index i = 0; i < n; ++i) {
        target -= w[i] * nearest2[i];
        if (target < 0.0) {
          pick = i;
          break;
        }
      }
    } else {
      pick = static_cast<Eigen::Index>(rng.UniformInt(static_cast<std::uint64_t>(n)));
    }
    result.units.row(j) = data.row(pick);
  }
  Eigen::MatrixXd sums(k, d);
  Eigen::VectorXd counts(k);
  std::vector<int> previous;
  for (int iteration = 0; iteration < o.max_iterations; ++iteration) {
    const PointIndex index(result.units);
    const std::vector<int> nearest = index.NearestAll(data, nullptr, o.num_threads);
    ++result.iterations;
    if (nearest == previous) break;
    sums.setZero();
    counts.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(nearest[static_cast<std::size_t>(i)]) += w[i] * data.row(i);
      counts[nearest[static_cast<std::size_t>(i)]] += w[i];
    }
    for (int j = 0; j < k; ++j) {
      if (counts[j] > 0) result.units.row(j) = sums.row(j) / counts[j];
    }
    previous = nearest;
  }
  const PointIndex index(result.units);
  Eigen::VectorXd distances;
  index.NearestAll(data, &distances, o.num_threads);
  result.quantization_error = w.dot(distances) / w.sum();
  result.topographic_error = std::numeric_limits<double>::quiet_NaN();
  return result;
}

int ParseCount(std::string_view text, std::string_view whole, const char* what) {
  int value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < 1 ||
      value > 1000000) {
    throw InvalidArgument(fmt::format("--discretize '{}': {} '{}' must be an integer in [1, 1e6]",
                                      Printable(whole, 40), what, Printable(text, 20)));
  }
  return value;
}

}  // namespace

void DiscretizationOptions::Validate() const {
  if ((rows == 0) != (columns == 0) || rows < 0 || columns < 0 || rows > 10000 || columns > 10000) {
    throw InvalidArgument(fmt::format(
        "SOM grid {} x {}: give both rows and columns in [1, 10000], or neither", rows, columns));
  }
  if (!(aspect >= 0.01 && aspect <= 100.0))
    throw InvalidArgument(fmt::format("SOM aspect = {} must be in [0.01, 100]", aspect));
  if (clusters < 0 || clusters > 10000000)
    throw InvalidArgument(fmt::format("k-means clusters = {} must be in [0, 1e7]", clusters));
  if (epochs < 1 || epochs > 100000)
    throw InvalidArgument(fmt::format("SOM epochs = {} must be in [1, 100000]", epochs));
  if (!(initial_radius >= 0.0 && initial_radius <= 1e6))
    throw InvalidArgument(
        fmt::format("SOM initial radius = {} must be in [0, 1e6]", initial_radius));
  if (!(final_radius > 0.0 && final_radius <= 1e6))
    throw InvalidArgument(fmt::format("SOM final radius = {} must be in (0, 1e6]", final_radius));
  if (max_iterations < 1 || max_iterations > 100000) {
    throw InvalidArgument(
        fmt::format("k-means max_iterations = {} must be in [1, 100000]", max_iterations));
  }
  if (num_threads < 0 || num_threads > 1024)
    throw InvalidArgument(fmt::format("num_threads = {} must be in [0, 1024]", num_threads));
}

DiscretizationOptions DiscretizationFromString(std::string_view text) {
  DiscretizationOptions options;
  const std::size_t colon = text.find(':');
  const std::string_view method = text.substr(0, colon);
  const std::string_view argument =
      colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  if (method == "som") {
    options.method = DiscretizationMethod::kSom;
    if (colon != std::string_view::npos) {
      const std::size_t x = argument.find('x');
      if (x == std::string_view::npos) {
        throw InvalidArgument(
            fmt::format("--discretize '{}': the SOM grid is ROWSxCOLUMNS, for example som:24x29",
                        Printable(text, 40)));
      }
      options.rows = ParseCount(argument.substr(0, x), text, "rows");
      options.columns = ParseCount(argument.substr(x + 1), text, "columns");
    }
  } else if (method == "kmeans") {
    options.method = DiscretizationMethod::kKMeans;
    if (colon == std::string_view::npos) {
      throw InvalidArgument(
          fmt::format("--discretize '{}': k-means needs a count, kmeans:K", Printable(text, 40)));
    }
    options.clusters = ParseCount(argument, text, "K");
  } else {
    throw InvalidArgument(
        fmt::format("--discretize '{}' is unknown: use som, som:ROWSxCOLUMNS or kmeans:K",
                    Printable(text, 40)));
  }
  options.Validate();
  return options;
}

std::string ToString(const DiscretizationOptions& options) {
  if (options.method == DiscretizationMethod::kKMeans)
    return fmt::format("kmeans:{}", options.clusters);
  return options.rows > 0 ? fmt::format("som:{}x{}", options.rows, options.columns) : "som";
}

std::array<int, 2> DefaultSomGrid(std::size_t n, double aspect) {
  const double units = 5.0 * std::sqrt(static_cast<double>(n));
  const int rows = std::max(1, static_cast<int>(std::lround(std::sqrt(units / aspect))));
  const int columns = std::max(1, static_cast<int>(std::floor(units / rows)));
  return {rows, columns};
}

int UnitCount(const DiscretizationOptions& options, std::size_t n) {
  if (options.method == DiscretizationMethod::kKMeans) {
    return options.clusters > 0
               ? options.clusters
               : static_cast<int>(std::round(5.0 * std::sqrt(static_cast<double>(n))));
  }
  const std::array<int, 2> grid = options.rows > 0
                                      ? std::array<int, 2>{options.rows, options.columns}
                                      : DefaultSomGrid(n, options.aspect);
  return grid[0] * grid[1];
}

Discretization Discretize(const PointMatrix& data, const DiscretizationOptions& options,
                          const Eigen::VectorXd* weights) {
  options.Validate();
  if (data.rows() < 2) {
    throw InvalidArgument(
        fmt::format("discretisation needs at least 2 distinct samples, not {}", data.rows()));
  }
  if (!data.allFinite()) throw InvalidArgument("discretisation: a sample is not finite");
  if (!(data.array().abs() <= ContinuousSampleSet::kMaxCoordinate).all()) {
    throw InvalidArgument(fmt::format("discretisation: a sample component is {:g}, outside {}",
                                      data.cwiseAbs().maxCoeff(),
                                      ContinuousSampleSet::kCoordinateRule));
  }
  const Eigen::VectorXd w = weights != nullptr ? *weights : Eigen::VectorXd::Ones(data.rows());
  if (w.size() != data.rows() || !(w.minCoeff() > 0.0) || !w.allFinite()) {
    throw InvalidArgument("discretisation: weights must be one positive finite number per sample");
  }
  return options.method == DiscretizationMethod::kSom ? TrainSom(data, w, options)
                                                      : TrainKMeans(data, w, options);
}

PointMatrix DistinctRows(const PointMatrix& data, Eigen::VectorXd* counts,
                         std::vector<int>* row_of) {
  const auto n = static_cast<std::size_t>(data.rows());
  const auto d = data.cols();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&](int a, int b) {
    for (Eigen::Index x = 0; x < d; ++x) {
      if (data(a, x) != data(b, x)) return data(a, x) < data(b, x);
    }
    return false;
  };
  std::stable_sort(order.begin(), order.end(), less);
  std::vector<int> first;  // the first row of each distinct value, in sorted order
  std::vector<double> count;
  if (row_of != nullptr) row_of->assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || less(order[i - 1], order[i])) {
      first.push_back(order[i]);
      count.push_back(0.0);
    }
    count.back() += 1.0;
    if (row_of != nullptr)
      (*row_of)[static_cast<std::size_t>(order[i])] = static_cast<int>(first.size()) - 1;
  }
  PointMatrix out(static_cast<Eigen::Index>(first.size()), d);
  for (std::size_t i = 0; i < first.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) = data.row(first[i]);
  if (counts != nullptr)
    *counts =
        Eigen::Map<const Eigen::VectorXd>(count.data(), static_cast<Eigen::Index>(count.size()));
  return out;
}

Graph BuildUnitGraph(const PointMatrix& units, const std::vector<int>& from,
                     const std::vector<int>& to) {
  GGK_CHECK(from.size() == to.size());
  const auto k = static_cast<int>(units.rows());
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    GGK_CHECK(from[i] >= 0 && from[i] < k && to[i] >= 0 && to[i] < k);
    if (from[i] != to[i]) pairs.emplace_back(std::min(from[i], to[i]), std::max(from[i], to[i]));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<Arc> edges;
  edges.reserve(pairs.size());
  for (const auto& [a, b] : pairs) {
    edges.push_back(
        {static_cast<NodeId>(a), static_cast<NodeId>(b), (units.row(a) - units.row(b)).norm()});
  }
  return Graph::Undirected(static_cast<NodeId>(k), std::move(edges), "unit graph");
}

}  // namespace ggk
