#pragma once
/// \file
/// Gaussian kernels on continuous states (paper section 6.2): the continuous GGK of Eq. 21,
/// K(s, c) = exp(-(ED(s, u(s)) + SP(u(s), c))^2 / (2 sigma^2)) with u(s) the unit nearest to s,
/// and the ordinary Gaussian kernel exp(-||s - c||^2 / (2 sigma^2)) with centers at the same
/// unit vectors. Both evaluate GaussianKernel, the one kernel formula of ggk.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/kernel_distances.h"
#include "ggk/bases/state_basis.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/point_index.h"

namespace ggk {

/// p state functions of a state vector s in R^d. Immutable; safe to share between threads.
class ContinuousKernelBasis final : public ContinuousBasis {
 public:
  static_assert(std::is_same_v<PointMatrix, PointIndex::PointMatrix>);

  /// The basis from its parts (how a saved model is loaded).
  /// \param type kGeodesicGaussian (Eq. 21) or kOrdinaryGaussian.
  /// \param units k x d unit vectors.
  /// \param centers p unit ids.
  /// \param center_distances for GGK, k x p: SP(unit u, center j), +infinity when unreachable;
  ///   ignored (may be empty) for OGK.
  /// \throws InvalidArgument for another type, sizes that disagree, a center out of range, a
  ///   negative or NaN distance, or a width outside [kMinKernelWidth, kMaxKernelWidth].
  ContinuousKernelBasis(BasisType type, PointMatrix units, std::vector<int> centers,
                        Eigen::MatrixXd center_distances, double sigma);
  /// The continuous GGK on the unit graph (one node per unit): SP from shortest paths.
  static ContinuousKernelBasis Geodesic(const Graph& graph, PointMatrix units,
                                        std::vector<int> centers, double sigma,
                                        const GeodesicDistanceOptions& options = {});
  /// The continuous OGK with centers at units.
  static ContinuousKernelBasis Ordinary(PointMatrix units, std::vector<int> centers, double sigma);

  BasisType type() const { return type_; }
  /// "ggk" or "ogk".
  std::string name() const override { return ToString(type_); }
  int num_features() const override { return static_cast<int>(centers_.size()); }
  int dimension() const override { return static_cast<int>(units().cols()); }
  /// "ggk:sigma=S,kernels=P" (or ogk).
  std::string Describe() const override;
  double sigma() const { return sigma_; }
  const PointMatrix& units() const { return index_->points(); }
  const std::vector<int>& centers() const { return centers_; }
  /// k x p SP(unit, center) for GGK; empty for OGK.
  const Eigen::MatrixXd& center_distances() const { return center_distances_; }

  /// The t x p distances D(s_i, c_j): ED(s, u(s)) + SP(u(s), c_j) for GGK, ||s - c_j|| for OGK.
  /// Parallel over rows with num_threads (0 = all); results do not depend on it.
  /// \throws InvalidArgument when the states have another dimension, or a component that is not
  ///   finite or above ContinuousSampleSet::kMaxCoordinate in magnitude.
  Eigen::MatrixXd Distances(const PointMatrix& states, int num_threads = 1) const;
  /// The t x p features GaussianKernel(D(s_i, c_j), sigma).
  Eigen::MatrixXd Features(const PointMatrix& states, int num_threads = 1) const override;

 private:
  void DistancesOf(const double* s, double* out) const;

  BasisType type_;
  std::shared_ptr<const PointIndex> index_;
  std::vector<int> centers_;
  Eigen::MatrixXd center_distances_;
  double sigma_;
};

}  // namespace ggk
