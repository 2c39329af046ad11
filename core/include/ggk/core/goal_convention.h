#pragma once
/// \file
/// How reaching a goal is modelled (docs/notation.md, "Goal conventions").

#include <array>
#include <string>
#include <string_view>

#include "ggk/core/enum_names.h"

namespace ggk {

/// kAbsorbing (default): entering a goal gives +1 and ends the episode; a goal is terminal (no
///   allowed actions), V*(G) = 0 and V*(s) = gamma^(d(s)-1). This is a reconstruction (RECON):
///   it reproduces the magnitude of the paper's Figure 3 MSEs, the continuing one does not.
/// kContinuing: R(s, a, s') = 1 if s' is a goal; goals are ordinary cells and walks run through
///   them; V*(s) = gamma^(d(s)-1) / (1 - gamma^2) with a single goal.
enum class GoalConvention { kAbsorbing, kContinuing };
/// The names of GoalConvention, in the order the command line and configs list them.
inline constexpr std::array<EnumName<GoalConvention>, 2> kGoalConventionNames = {{
    {GoalConvention::kAbsorbing, "absorbing"},
    {GoalConvention::kContinuing, "continuing"},
}};

/// "absorbing" or "continuing".
std::string ToString(GoalConvention convention);
/// Parses "absorbing" or "continuing"; throws InvalidArgument naming the value otherwise.
GoalConvention GoalConventionFromString(std::string_view text);

}  // namespace ggk
