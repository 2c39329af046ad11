#include "ggk/bases/continuous_basis.h"

#include <fmt/format.h>

#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/error.h"

namespace ggk {

SparseBasisValues ContinuousBasis::SparseFeatures(const PointMatrix& states,
                                                  int num_threads) const {
  return Features(states, num_threads).sparseView(0.0, 0.0);
}

void ContinuousBasis::CheckStates(const PointMatrix& states, const char* owner) const {
  if (states.cols() != dimension()) {
    throw InvalidArgument(fmt::format("{}: states have {} components, the basis {}", owner,
                                      states.cols(), dimension()));
  }
  if (!(states.array().abs() <= ContinuousSampleSet::kMaxCoordinate).all()) {
    throw InvalidArgument(fmt::format("{}: a state component is not finite or outside {}", owner,
                                      ContinuousSampleSet::kCoordinateRule));
  }
}

}  // namespace ggk
