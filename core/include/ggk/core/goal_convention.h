#pragma once
/// \file
/// How reaching a goal is modelled (docs/notation.md, "Goal conventions").

#include <string>
#include <string_view>

namespace ggk {

/// kAbsorbing (default): entering a goal gives +1 and ends the episode; a goal is terminal (no
///   allowed actions), V*(G) = 0 and V*(s) = gamma^(d(s)-1). This is a reconstruction (RECON):
///   it reproduces the magnitude of the paper's Figure 3 MSEs, the continuing one does not.
/// kContinuing: R(s, a, s') = 1 if s' is a goal; goals are ordinary cells and walks run through
///   them; V*(s) = gamma^(d(s)-1) / (1 - gamma^2) with a single goal.
enum class GoalConvention { kAbsorbing, kContinuing };

/// "absorbing" or "continuing".
std::string ToString(GoalConvention convention);
/// Parses "absorbing" or "continuing"; throws InvalidArgument naming the value otherwise.
GoalConvention GoalConventionFromString(std::string_view text);

}  // namespace ggk
