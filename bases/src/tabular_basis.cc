#include "ggk/bases/tabular_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

TabularBasis::TabularBasis(int num_states) {
  if (num_states < 1)
    throw InvalidArgument(fmt::format("TabularBasis: num_states = {} must be >= 1", num_states));
  SparseBasisValues identity(num_states, num_states);
  identity.setIdentity();
  SetSparseValues(std::move(identity));
}

}  // namespace ggk
