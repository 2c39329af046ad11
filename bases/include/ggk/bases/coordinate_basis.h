#pragma once
/// \file
/// A continuous basis on a finite domain: f_j(s) = g_j(Coordinates(s)) for a ContinuousBasis g
/// (Fourier, tile coding, polynomial, RBF grid) on the box of the domain's coordinates. The
/// chain walk's polynomial basis of the LSPI paper is this with poly:degree=4.

#include <memory>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/bases/state_basis.h"
#include "ggk/core/domain.h"

namespace ggk {

class CoordinateBasis final : public StateBasis {
 public:
  /// The values of `spec` at every state's coordinates, in the box of their range (StateBox::Of);
  /// sparse when the family is (tile coding).
  CoordinateBasis(const PeerBasisSpec& spec, const Domain& domain);
  BasisType type() const override { return type_; }
  /// The function family on the coordinates.
  const ContinuousBasis& functions() const { return *functions_; }

 private:
  BasisType type_;
  std::shared_ptr<const ContinuousBasis> functions_;
};

}  // namespace ggk
