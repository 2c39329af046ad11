#include "ggk/bases/coordinate_basis.h"

namespace ggk {

CoordinateBasis::CoordinateBasis(const PeerBasisSpec& spec, const Domain& domain)
    : type_(spec.type) {
  ContinuousBasis::PointMatrix coordinates(domain.num_states(), domain.coordinate_dimension());
  for (StateId s = 0; s < domain.num_states(); ++s)
    coordinates.row(s) = domain.Coordinates(s).transpose();
  functions_ = spec.Create(StateBox::Of(coordinates));
  if (functions_->is_sparse()) {
    SetSparseValues(functions_->SparseFeatures(coordinates));
  } else {
    values_ = functions_->Features(coordinates);
  }
}

}  // namespace ggk
