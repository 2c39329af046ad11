#pragma once
// Private: argument checks shared by the kernel bases.

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/types.h"

namespace ggk::internal {

inline void CheckKernelArguments(const std::vector<StateId>& centers, int n, double sigma,
                                 const char* name) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw InvalidArgument(fmt::format("{}: sigma = {} must be finite and > 0", name, sigma));
  }
  if (centers.empty()) throw InvalidArgument(fmt::format("{}: needs at least one center", name));
  for (StateId c : centers) {
    if (c < 0 || c >= n)
      throw InvalidArgument(fmt::format("{}: center {} is outside [0, {})", name, c, n));
  }
}

}  // namespace ggk::internal
