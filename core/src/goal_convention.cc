#include "ggk/core/goal_convention.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(GoalConvention convention) {
  return convention == GoalConvention::kAbsorbing ? "absorbing" : "continuing";
}

GoalConvention GoalConventionFromString(std::string_view text) {
  if (text == "absorbing") return GoalConvention::kAbsorbing;
  if (text == "continuing") return GoalConvention::kContinuing;
  throw InvalidArgument(fmt::format(
      "goal convention '{}' is unknown: use 'absorbing' (the default) or 'continuing'", text));
}

}  // namespace ggk
