#include "ggk/bases/tabular_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

TabularBasis::TabularBasis(int num_states) {
  if (num_states < 1)
    throw InvalidArgument(fmt::format("TabularBasis: num_states = {} must be >= 1", num_states));
  values_ = Eigen::MatrixXd::Identity(num_states, num_states);
}

}  // namespace ggk
