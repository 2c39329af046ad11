#include "ggk/core/continuous_domain.h"

#include <fmt/format.h>

namespace ggk {

std::vector<std::string> ContinuousDomain::StateNames() const {
  std::vector<std::string> names;
  for (int k = 0; k < dimension(); ++k) names.push_back(fmt::format("s{}", k));
  return names;
}

}  // namespace ggk
