#include "ggk/graph/graph_method.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <vector>

#include "ggk/core/error.h"

namespace ggk {
namespace {

[[noreturn]] void Bad(std::string_view text, std::string_view why) {
  throw InvalidArgument(fmt::format("graph method '{}': {}; use {} (docs/robust-graphs.md)",
                                    Printable(text), why, GraphMethod::kForms));
}

double Number(std::string_view field, std::string_view whole) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), x);
  if (field.empty() || error != std::errc() || end != field.data() + field.size() ||
      !std::isfinite(x)) {
    Bad(whole, fmt::format("'{}' is not a number", Printable(field)));
  }
  return x;
}

int Count(std::string_view field, std::string_view whole) {
  const double x = Number(field, whole);
  if (x != std::floor(x) || x < 1 || x > 1e9)
    Bad(whole, fmt::format("{} must be an integer from 1 to 10^9", Printable(field)));
  return static_cast<int>(x);
}

}  // namespace

GraphMethod GraphMethod::Parse(std::string_view text) {
  std::vector<std::string_view> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t colon = text.find(':', begin);
    parts.push_back(text.substr(begin, colon - begin));
    if (colon == std::string_view::npos) break;
    begin = colon + 1;
  }
  const std::string_view name = parts[0];
  GraphMethod m;
  const auto arity = [&](std::size_t most) {
    if (parts.size() > most + 1)
      Bad(text, fmt::format("{} takes at most {} parameter(s)", name, most));
  };
  if (name == "naive") {
    arity(0);
  } else if (name == "min-count") {
    arity(1);
    m.kind = Kind::kMinCount;
    if (parts.size() > 1) m.min_count = Count(parts[1], text);
  } else if (name == "min-share") {
    arity(1);
    m.kind = Kind::kMinShare;
    if (parts.size() > 1) m.min_share = Number(parts[1], text);
    if (!(m.min_share > 0.0 && m.min_share <= 1.0))
      Bad(text, "the share Q must be greater than 0 and at most 1");
  } else if (name == "neg-log-p") {
    arity(0);
    m.kind = Kind::kNegLogP;
  } else if (name == "inverse-count") {
    arity(0);
    m.kind = Kind::kInverseCount;
  } else if (name == "split") {
    arity(0);
    m.kind = Kind::kSplit;
  } else if (name == "prune") {
    arity(2);
    m.kind = Kind::kPrune;
    if (parts.size() > 1) m.max_shortcut = Number(parts[1], text);
    if (!(m.max_shortcut > 1.0 && m.max_shortcut <= 1e6))
      Bad(text, "the short-cut score R must be greater than 1 and at most 10^6");
    if (parts.size() > 2) m.prune_below = Count(parts[2], text);
  } else {
    Bad(text, "unknown method");
  }
  return m;
}

std::string GraphMethod::ToString() const {
  switch (kind) {
    case Kind::kNaive:
      return "naive";
    case Kind::kMinCount:
      return fmt::format("min-count:{}", min_count);
    case Kind::kMinShare:
      return fmt::format("min-share:{}", min_share);
    case Kind::kNegLogP:
      return "neg-log-p";
    case Kind::kInverseCount:
      return "inverse-count";
    case Kind::kPrune:
      return fmt::format("prune:{}:{}", max_shortcut, prune_below);
    case Kind::kSplit:
      return "split";
  }
  return "naive";
}

}  // namespace ggk
