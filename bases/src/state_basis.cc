#include "ggk/bases/state_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(BasisType type) {
  switch (type) {
    case BasisType::kOrdinaryGaussian:
      return "ogk";
    case BasisType::kGeodesicGaussian:
      return "ggk";
    case BasisType::kLaplacianEigen:
      return "gle";
    case BasisType::kDiffusionWavelet:
      return "dw";
    case BasisType::kTabular:
      return "tabular";
  }
  return "unknown";
}

BasisType BasisTypeFromString(std::string_view text) {
  for (auto t : {BasisType::kOrdinaryGaussian, BasisType::kGeodesicGaussian,
                 BasisType::kLaplacianEigen, BasisType::kDiffusionWavelet, BasisType::kTabular}) {
    if (text == ToString(t)) return t;
  }
  throw InvalidArgument(
      fmt::format("basis '{}' is unknown: use ogk, ggk, gle, dw or tabular", text));
}

}  // namespace ggk
