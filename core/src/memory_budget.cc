#include "ggk/core/memory_budget.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "ggk/core/error.h"
#include "ggk/core/memory_estimate.h"

namespace ggk {
namespace {

std::uint64_t FromEnvironment(const char* text) {
  const std::string_view s(text);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  const std::string_view suffix(end, static_cast<std::size_t>(s.data() + s.size() - end));
  int shift = -1;
  if (suffix.empty()) shift = 0;
  if (suffix == "K" || suffix == "k") shift = 10;
  if (suffix == "M" || suffix == "m") shift = 20;
  if (suffix == "G" || suffix == "g") shift = 30;
  if (suffix == "T" || suffix == "t") shift = 40;
  if (s.empty() || ec != std::errc() || shift < 0 || value == 0 ||
      value > (std::numeric_limits<std::uint64_t>::max() >> shift)) {
    throw InvalidArgument(fmt::format(
        "GGK_MEMORY_LIMIT = '{}' is not a size: use bytes or a number with K, M, G or T, for "
        "example 8G",
        Printable(s, 40)));
  }
  return value << shift;
}

std::uint64_t HalfOfAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024 / 2;
  }
  return std::uint64_t{4} << 30;
}

}  // namespace

std::uint64_t MemoryBudget() {
  if (const char* text = std::getenv("GGK_MEMORY_LIMIT")) return FromEnvironment(text);
  static const std::uint64_t budget = HalfOfAvailable();
  return budget;
}

void CheckMemory(std::string_view what, std::uint64_t bytes) {
  MemoryEstimate().Add(std::string(what), static_cast<double>(bytes), 1.0).Check(what);
}

}  // namespace ggk
