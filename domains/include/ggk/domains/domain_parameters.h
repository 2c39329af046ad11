#pragma once
/// \file
/// Parameter files of the parametrised domains (chain:FILE, mountain-car:FILE, ...): one JSON
/// object whose keys are the domain's parameter names, each checked against its rule with the
/// file, line and column in the message; and the canonical text of a parameter set, which names a
/// domain's exact setting in reference files.

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/json_value.h"
#include "ggk/core/number_rule.h"

namespace ggk {

/// A numeric parameter: its key, where its value goes, and its rule (an integer literal when
/// rule.integer).
struct DomainParameter {
  std::string_view key;
  double* value;
  NumberRule rule;
};

/// Reads the JSON object in `path`: each key in `numbers` is read into its value (absent keys keep
/// theirs), each key in `others` is handed to `read_other`; any other key is refused, naming the
/// known ones. \throws ParseError "FILE:LINE:COLUMN: field 'KEY': ..." for a bad value or key.
void ReadDomainParameters(const std::string& path, std::span<const DomainParameter> numbers,
                          std::span<const std::string_view> others = {},
                          const std::function<void(const JsonField&)>& read_other = {});

/// "key=value key=value" in table order, values in shortest round-trip form.
std::string ParameterText(std::span<const DomainParameter> parameters);

/// The options of a domain from its parameter file: Options has `std::vector<DomainParameter>
/// Parameters()` (its fields by name) and `void Validate() const` (their joint rules).
/// \throws ParseError for a bad key or value, or a combination Validate refuses (naming the file).
template <typename Options>
Options ReadDomainOptions(const std::string& path) {
  Options options;
  ReadDomainParameters(path, options.Parameters());
  try {
    options.Validate();
  } catch (const InvalidArgument& e) {
    throw ParseError(path, 0, 0, e.what());
  }
  return options;
}

/// ParameterText of a copy of `options`.
template <typename Options>
std::string OptionsText(Options options) {
  return ParameterText(options.Parameters());
}

}  // namespace ggk
