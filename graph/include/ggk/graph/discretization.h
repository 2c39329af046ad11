#pragma once
/// \file
/// Discretising continuous states into units: a self-organising map (Kohonen 1995; paper section
/// 6.2) or k-means, and the graph of units that the transitions induce (one node per unit, an
/// edge where a sample's s and s' fall in different units, weight = the units' Euclidean
/// distance).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/enum_names.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/point_index.h"

namespace ggk {

enum class DiscretizationMethod { kSom, kKMeans };
inline constexpr std::array<EnumName<DiscretizationMethod>, 2> kDiscretizationMethodNames = {{
    {DiscretizationMethod::kSom, "som"},
    {DiscretizationMethod::kKMeans, "kmeans"},
}};

struct DiscretizationOptions {
  DiscretizationMethod method = DiscretizationMethod::kSom;
  /// SOM grid rows x columns; 0 x 0 picks the default size: 5 sqrt(n) units (Vesanto et al.
  /// 2000), rows = round(sqrt(units / aspect)), columns = floor(units / rows), which gives the
  /// paper's 24 x 29 for 20,000 samples.
  int rows = 0;
  int columns = 0;
  /// RECON: columns / rows of the default grid (29 / 24, the paper's map, rounded).
  double aspect = 1.2;
  /// k-means: the number of units, >= 1 (0: the SOM's default count, 5 sqrt(n)).
  int clusters = 0;
  /// SOM batch epochs, and the neighbourhood radius (grid units) of the first and last epoch,
  /// shrinking geometrically. Initial radius 0 means max(rows, columns) / 4 (at least 1).
  int epochs = 30;
  double initial_radius = 0.0;
  double final_radius = 1.0;
  /// k-means: Lloyd iterations at most, after k-means++ seeding.
  int max_iterations = 100;
  /// Seed and trial of the k-means++ seeding, Rng::ForStream(seed, trial, kDiscretization) (the
  /// SOM starts from the data's principal plane, no randomness).
  std::uint64_t seed = 1;
  std::uint64_t trial = 0;
  /// Threads of the nearest-unit searches; results do not depend on it.
  int num_threads = 1;
  /// \throws InvalidArgument naming the field, value and rule.
  void Validate() const;
};

/// "som[:RxC]" or "kmeans:K" (the CLI's --discretize). \throws InvalidArgument otherwise.
DiscretizationOptions DiscretizationFromString(std::string_view text);
std::string ToString(const DiscretizationOptions& options);

/// The units of a discretisation and how well they fit the data.
struct Discretization {
  DiscretizationMethod method = DiscretizationMethod::kSom;
  /// k x d unit vectors; for a SOM, unit r * columns + c is grid cell (r, c).
  PointIndex::PointMatrix units;
  int rows = 0;
  int columns = 0;
  /// Mean Euclidean distance from each sample to its nearest unit.
  double quantization_error = 0.0;
  /// SOM: the fraction of samples whose nearest and second-nearest units are not grid neighbours
  /// (4-neighbourhood); NaN for k-means.
  double topographic_error = 0.0;
  int iterations = 0;
};

/// The default SOM grid for n samples: {rows, columns}.
std::array<int, 2> DefaultSomGrid(std::size_t n, double aspect);
/// The number of units `options` makes from n samples (rows x columns, the default grid, or K).
int UnitCount(const DiscretizationOptions& options, std::size_t n);

/// Trains the discretisation on the rows of `data` (n x d, n >= 2), row i standing for
/// weights[i] samples when given (DistinctRows: identical states counted once, the same fit).
/// Deterministic for a given options.seed, whatever num_threads.
/// \throws InvalidArgument for bad options, too few samples, more units than (distinct) samples,
///   weights that are not positive, or a component that is not finite or above
///   ContinuousSampleSet::kMaxCoordinate in magnitude.
Discretization Discretize(const PointIndex::PointMatrix& data, const DiscretizationOptions& options,
                          const Eigen::VectorXd* weights = nullptr);

/// The distinct rows of `data` in lexicographic order, how often each occurs (`counts`), and for
/// every row of `data` the index of its distinct row (`row_of`).
PointIndex::PointMatrix DistinctRows(const PointIndex::PointMatrix& data, Eigen::VectorXd* counts,
                                     std::vector<int>* row_of);

/// The graph of units: an edge u(s) -- u(s') (undirected, weight = the Euclidean distance between
/// the two unit vectors) for every sample whose s and s' map to different units; repeated pairs
/// give one edge. `from` and `to` are the units of each sample's s and s'.
Graph BuildUnitGraph(const PointIndex::PointMatrix& units, const std::vector<int>& from,
                     const std::vector<int>& to);

}  // namespace ggk
