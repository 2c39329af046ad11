#pragma once
/// \file
/// Basic identifiers and constants shared by every ggk module.

#include <cstdint>
#include <limits>

namespace ggk {

/// Index of a state of a finite MDP, 0-based. 32 bits: ggk targets up to about 2e9 states.
using StateId = std::int32_t;
/// Index of an action, 0-based.
using ActionId = std::int32_t;

/// Returned as a policy's action in a terminal state (one without allowed actions).
inline constexpr ActionId kNoAction = -1;

/// Distance to a node that cannot be reached. Kernel values at such a distance are exactly 0.
inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

}  // namespace ggk
