#include "ggk/domains/domain_parameters.h"

#include <fmt/format.h>

#include <algorithm>

namespace ggk {

void ReadDomainParameters(const std::string& path, std::span<const DomainParameter> numbers,
                          std::span<const std::string_view> others,
                          const std::function<void(const JsonField&)>& read_other) {
  const JsonValue root = JsonValue::ParseFile(path);
  const JsonField file(root, path, "");
  file.RequireObject();
  for (const JsonValue::Member& member : root.members()) {
    const JsonField field = file.Member(member);
    const auto number = std::find_if(numbers.begin(), numbers.end(),
                                     [&](const DomainParameter& p) { return p.key == member.key; });
    if (number != numbers.end()) {
      *number->value = field.Number(number->rule);
      continue;
    }
    if (std::find(others.begin(), others.end(), member.key) != others.end() && read_other) {
      read_other(field);
      continue;
    }
    std::string known;
    for (const DomainParameter& p : numbers)
      known += fmt::format("{}{}", known.empty() ? "" : ", ", p.key);
    for (std::string_view k : others) known += fmt::format("{}{}", known.empty() ? "" : ", ", k);
    field.Fail(fmt::format("is not a parameter of this domain (known: {})", known));
  }
}

std::string ParameterText(std::span<const DomainParameter> parameters) {
  std::string out;
  for (const DomainParameter& p : parameters) {
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", p.key, *p.value);
  }
  return out;
}

}  // namespace ggk
