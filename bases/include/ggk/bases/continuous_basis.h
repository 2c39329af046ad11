#pragma once
/// \file
/// Bases of continuous states: p functions of a state vector in R^d, evaluated on a t x d matrix
/// of states at once. The continuous GGK and OGK on units (ContinuousKernelBasis, paper section
/// 6.2) and the bases researchers compare with (FourierBasis, TileCoding, PolynomialBasis,
/// RbfGrid; docs/bases-comparison.md) share this interface, so ContinuousLspi, models, the
/// experiment runner and a user's own basis (derive from it) all take any of them.

#include <Eigen/Core>
#include <string>

#include "ggk/bases/state_basis.h"
#include "ggk/core/parallel_for.h"

namespace ggk {

struct StateBox;

/// p functions of s in R^d. Immutable; safe to share between threads.
class ContinuousBasis {
 public:
  using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  virtual ~ContinuousBasis() = default;
  /// The family as the command line, configs and models name it: "ggk", "ogk", "fourier",
  /// "tiles", "poly", "rbf-grid", or a user's own.
  virtual std::string name() const = 0;
  /// d.
  virtual int dimension() const = 0;
  /// p.
  virtual int num_features() const = 0;
  /// Whether the features are mostly zero (tile coding): LSPI then takes the sparse LSTD-Q path
  /// with SparseFeatures, and nothing forms the t x p dense matrix.
  virtual bool is_sparse() const { return false; }
  /// The t x p features of the rows of `states`, parallel over rows with num_threads (0 = all);
  /// results do not depend on it.
  /// \throws InvalidArgument when the states have another dimension, or a component that is not
  ///   finite or above ContinuousSampleSet::kMaxCoordinate in magnitude.
  virtual Eigen::MatrixXd Features(const PointMatrix& states, int num_threads = 1) const = 0;
  /// The same features, row-major sparse. The default drops the zeros of Features; sparse
  /// bases build it directly.
  virtual SparseBasisValues SparseFeatures(const PointMatrix& states, int num_threads = 1) const;
  /// The family's parameters as a spec that PeerBasisSpec::Parse reads back
  /// ("fourier:order=3,coupling=full"), for result tables and JSON outputs.
  virtual std::string Describe() const = 0;
  /// The box a peer family scales states into (model files keep it); nullptr for others.
  virtual const StateBox* scaling_box() const { return nullptr; }

 protected:
  /// The check every Features implementation starts with (the \throws above), naming `owner`.
  void CheckStates(const PointMatrix& states, const char* owner) const;
  /// The rows x p features, `row(i, f)` writing the p values of row i into `f` (a row of the
  /// result), parallel over rows with num_threads: the loop every dense family shares.
  template <typename Row>
  static Eigen::MatrixXd EvaluateRows(Eigen::Index rows, int p, int num_threads, const Row& row) {
    Eigen::MatrixXd out(rows, p);
    ParallelFor(
        static_cast<std::size_t>(rows), num_threads, [&](std::size_t begin, std::size_t end) {
          for (auto i = static_cast<Eigen::Index>(begin); i < static_cast<Eigen::Index>(end); ++i) {
            auto f = out.row(i);
            row(i, f);
          }
        });
    return out;
  }
};

}  // namespace ggk
