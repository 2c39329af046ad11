#include "ggk/core/memory_estimate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/memory_budget.h"

namespace ggk {

MemoryEstimate& MemoryEstimate::Add(std::string what, double count, double bytes_each) {
  GGK_CHECK(count >= 0 && bytes_each >= 0);  // NaN fails too
  if (count > 0 && bytes_each > 0) parts_.push_back({std::move(what), count * bytes_each});
  return *this;
}

MemoryEstimate& MemoryEstimate::Add(const MemoryEstimate& other, double factor) {
  GGK_CHECK(factor >= 0);
  for (const Part& part : other.parts_) {
    if (factor > 0) parts_.push_back({part.what, part.bytes * factor});
  }
  return *this;
}

double MemoryEstimate::bytes() const {
  double total = 0.0;
  for (const Part& part : parts_) total += part.bytes;
  return total;
}

std::string MemoryEstimate::Describe() const {
  std::vector<Part> largest = parts_;
  std::stable_sort(largest.begin(), largest.end(),
                   [](const Part& a, const Part& b) { return a.bytes > b.bytes; });
  std::string text = ReadableBytes(bytes());
  if (largest.size() < 2) return text;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, largest.size()); ++i) {
    text += fmt::format("{}{} {}", i == 0 ? ": " : ", ", largest[i].what,
                        ReadableBytes(largest[i].bytes));
  }
  if (largest.size() > 2) text += ", ...";
  return text;
}

void MemoryEstimate::Check(std::string_view what) const {
  const std::uint64_t budget = MemoryBudget();
  if (bytes() <= static_cast<double>(budget)) return;
  throw ResourceExhausted(fmt::format(
      "{} needs about {}, more than the {} bytes ggk may use (GGK_MEMORY_LIMIT raises it)", what,
      Describe(), budget));
}

std::string ReadableBytes(double bytes) {
  if (bytes < 1024) return fmt::format("{:.0f} bytes", bytes);
  static constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = bytes / 1024;
  std::size_t unit = 0;
  while (value >= 1024 && unit + 1 < std::size(kUnits)) {
    value /= 1024;
    ++unit;
  }
  if (value >= 1024) return fmt::format("{:.3g} bytes", bytes);  // past EiB: an absurd request
  return fmt::format("{:.1f} {}", value, kUnits[unit]);
}

}  // namespace ggk
