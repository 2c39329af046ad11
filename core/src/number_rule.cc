#include "ggk/core/number_rule.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

bool NumberRule::Holds(double x) const {
  if (!std::isfinite(x)) return false;
  if (integer && x != std::floor(x)) return false;
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  return above && below;
}

namespace {
// 1000000 rather than 1e+06; 1e-100 and 1e+100 as they are.
std::string Shown(double x) {
  return x == std::floor(x) && std::abs(x) < 1e16 ? fmt::format("{:.0f}", x)
                                                  : fmt::format("{:g}", x);
}
}  // namespace

std::string NumberRule::Text() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  const std::string kind = integer ? "an integer " : "";
  if (has_min && has_max && !min_open && !max_open)
    return fmt::format("{}from {} to {}", kind, Shown(min), Shown(max));
  std::string text;
  if (has_min) text = fmt::format("{} {}", min_open ? "greater than" : "at least", Shown(min));
  if (has_max) {
    text += fmt::format("{}{} {}", text.empty() ? "" : " and ", max_open ? "less than" : "at most",
                        Shown(max));
  }
  if (text.empty()) text = "finite";
  return integer ? "an integer " + text : text;
}

void NumberRule::Check(double value, std::string_view what) const {
  if (!Holds(value))
    throw InvalidArgument(fmt::format("{} = {} must be {}", what, Shown(value), Text()));
}

}  // namespace ggk
