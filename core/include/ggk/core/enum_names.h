#pragma once
/// \file
/// One table of names per public enum: ToString, FromString, the command line's allowed values,
/// the config schema's rules and the docs all read it, so a name is written once.

#include <fmt/format.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/error.h"

namespace ggk {

/// One value of an enum and its name in files, configs and on the command line.
template <typename Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

/// The name of `value` in `names`. \throws InternalError when the table lacks it (a bug).
template <typename Enum, std::size_t N>
std::string EnumToString(const std::array<EnumName<Enum>, N>& names, Enum value) {
  for (const EnumName<Enum>& entry : names) {
    if (entry.value == value) return std::string(entry.name);
  }
  GGK_CHECK(false);
  return {};
}

/// "a, b or c": the names in table order.
template <typename Enum, std::size_t N>
std::string EnumChoices(const std::array<EnumName<Enum>, N>& names) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += names[i].name;
  }
  return out;
}

/// The value named `text`.
/// \throws InvalidArgument "WHAT 'TEXT' is unknown: use a, b or c".
template <typename Enum, std::size_t N>
Enum EnumFromString(const std::array<EnumName<Enum>, N>& names, std::string_view text,
                    std::string_view what) {
  for (const EnumName<Enum>& entry : names) {
    if (entry.name == text) return entry.value;
  }
  throw InvalidArgument(
      fmt::format("{} '{}' is unknown: use {}", what, Printable(text, 40), EnumChoices(names)));
}

/// The names in table order (the command line's allowed values).
template <typename Enum, std::size_t N>
std::vector<std::string> EnumNames(const std::array<EnumName<Enum>, N>& names) {
  std::vector<std::string> out;
  for (const EnumName<Enum>& entry : names) out.emplace_back(entry.name);
  return out;
}

}  // namespace ggk
