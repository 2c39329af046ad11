#include "ggk/core/goal_convention.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(GoalConvention convention) {
  return EnumToString(kGoalConventionNames, convention);
}

GoalConvention GoalConventionFromString(std::string_view text) {
  return EnumFromString(kGoalConventionNames, text, "goal convention");
}

}  // namespace ggk
