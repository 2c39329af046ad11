#pragma once
/// \file
/// The range of one numeric setting: the single rule that its config key, its command-line flag
/// and the library's option check all read, so that no setting is accepted by one and refused by
/// another (issue 31: a config with sigma 1e-101 passed the schema, was written, then refused).

#include <string>
#include <string_view>

namespace ggk {

/// A numeric setting's rule: a finite number (an integer when `integer`) between `min` and `max`,
/// each bound included unless its `_open` flag says otherwise. An infinite bound means none.
struct NumberRule {
  double min;
  double max;
  bool min_open = false;
  bool max_open = false;
  bool integer = false;

  /// Whether `x` follows the rule (NaN and infinities never do).
  bool Holds(double x) const;
  /// The rule as a user reads it: "at least 1", "greater than 0", "from 1 to 64",
  /// "greater than 0 and less than 1", "an integer from 1 to 64"; never a type's limits.
  std::string Text() const;
  /// \throws InvalidArgument "WHAT = VALUE must be TEXT" unless Holds(value).
  void Check(double value, std::string_view what) const;
};

}  // namespace ggk
