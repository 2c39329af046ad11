#include "ggk/bases/state_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(BasisType type) { return EnumToString(kBasisTypeNames, type); }

BasisType BasisTypeFromString(std::string_view text) {
  return EnumFromString(kBasisTypeNames, text, "basis");
}

}  // namespace ggk
