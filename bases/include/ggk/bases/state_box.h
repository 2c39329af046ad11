#pragma once
/// \file
/// The box [low, high] that the peer bases scale states into: x~ = (x - low) / (high - low),
/// component by component, so every family works on [0, 1]^d (Konidaris et al. 2011 for the
/// Fourier basis; tiles3 for tile coding).

#include <Eigen/Core>

#include "ggk/bases/continuous_basis.h"

namespace ggk {

struct StateBox {
  Eigen::VectorXd low;
  Eigen::VectorXd high;

  /// The bounding box of the rows of `states` (a sample set's range when a domain has no box);
  /// a component with one value gets [v - 0.5, v + 0.5].
  /// \throws InvalidArgument for no rows.
  static StateBox Of(const ContinuousBasis::PointMatrix& states);

  int dimension() const { return static_cast<int>(low.size()); }
  /// \throws InvalidArgument naming `owner` unless low and high have the same size >= 1, are
  ///   finite and low < high in every component.
  void Validate(const char* owner) const;
  /// The rows of `states` scaled into the box's unit cube (not clamped).
  ContinuousBasis::PointMatrix Scaled(const ContinuousBasis::PointMatrix& states) const;
};

}  // namespace ggk
