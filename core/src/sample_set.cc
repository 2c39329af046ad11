#include "ggk/core/sample_set.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "ggk/core/atomic_file.h"
#include "ggk/core/csv_reader.h"
#include "ggk/core/domain.h"
#include "ggk/core/error.h"

namespace ggk {
namespace {

constexpr std::array<std::string_view, 5> kColumns = {"s", "a", "r", "s_next", "absorbing"};
constexpr std::string_view kHeader = "s,a,r,s_next,absorbing";

// Returns an empty string when the sample fits the domain, else the rule it breaks.
std::string CheckAgainst(const Sample& x, const Domain& domain, bool check_transitions) {
  const int n = domain.num_states();
  const int m = domain.num_actions();
  if (x.s < 0 || x.s >= n) return fmt::format("state s = {} is outside [0, {})", x.s, n);
  if (x.s_next < 0 || x.s_next >= n) {
    return fmt::format("state s_next = {} is outside [0, {})", x.s_next, n);
  }
  if (x.a < 0 || x.a >= m) return fmt::format("action a = {} is outside [0, {})", x.a, m);
  if (!domain.IsAllowed(x.s, x.a)) {
    return fmt::format("action a = {} ({}) is not allowed in state s = {} of {}", x.a,
                       domain.ActionName(x.a), x.s, domain.name());
  }
  if (check_transitions && !domain.CanProduce(x.s, x.a, {x.s_next, x.r, x.absorbing})) {
    return fmt::format(
        "the transition s = {}, a = {} ({}) -> s_next = {}, r = {}, absorbing = {} cannot happen "
        "in {} (samples of another model: skip this check, --samples-unchecked)",
        x.s, x.a, domain.ActionName(x.a), x.s_next, x.r, x.absorbing ? 1 : 0, domain.name());
  }
  return {};
}

}  // namespace

SampleSet SampleSet::ReadCsv(const std::string& path, const Domain* domain,
                             bool check_transitions) {
  CsvReader reader(path);
  if (!reader.NextRow()) {
    throw ParseError(path, 1, 1, fmt::format("file is empty; expected the header '{}'", kHeader));
  }
  std::array<int, 5> index_of{-1, -1, -1, -1, -1};
  for (int i = 0; i < reader.num_fields(); ++i) {
    const std::string_view name = reader.field(i);
    int which = -1;
    for (int k = 0; k < 5; ++k) {
      if (name == kColumns[k]) which = k;
    }
    if (which < 0) {
      reader.Fail(i,
                  fmt::format("unknown column '{}' in header; the columns are {}", name, kHeader));
    }
    if (index_of[which] >= 0)
      reader.Fail(i, fmt::format("column '{}' appears twice in header", name));
    index_of[which] = i;
  }
  for (int k = 0; k < 5; ++k) {
    if (index_of[k] < 0) {
      throw ParseError(
          path, reader.line(), 1,
          fmt::format("header lacks column '{}'; the columns are {}", kColumns[k], kHeader));
    }
  }
  SampleSet set;
  while (reader.NextRow()) {
    if (reader.num_fields() != 5) {
      throw ParseError(
          path, reader.line(), 1,
          fmt::format("row has {} fields, expected 5 ({})", reader.num_fields(), kHeader));
    }
    Sample x;
    const auto state = [&](int k) {
      const std::int64_t v = reader.Int(index_of[k], kColumns[k]);
      if (v < 0 || v > std::numeric_limits<StateId>::max()) {
        reader.Fail(index_of[k],
                    fmt::format("field '{}' = {} is negative or too large", kColumns[k], v));
      }
      return static_cast<StateId>(v);
    };
    x.s = state(0);
    x.a = state(1);
    x.r = reader.Double(index_of[2], "r");
    x.s_next = state(3);
    const std::int64_t flag = reader.Int(index_of[4], "absorbing");
    if (flag != 0 && flag != 1) {
      reader.Fail(index_of[4], fmt::format("field 'absorbing' = {} must be 0 or 1", flag));
    }
    x.absorbing = flag == 1;
    if (domain != nullptr) {
      const std::string broken = CheckAgainst(x, *domain, check_transitions);
      if (!broken.empty()) throw ParseError(path, reader.line(), 1, broken);
    }
    set.push_back(x);
  }
  // Every command that reads samples learns or builds from them: none has a use for zero.
  if (set.empty()) throw ParseError(path, 2, 1, "the file holds no samples, only the header");
  return set;
}

void SampleSet::WriteCsv(const std::string& path) const {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << kHeader << '\n';
    fmt::memory_buffer buffer;
    for (const Sample& x : samples_) {
      buffer.clear();
      // fmt's default double format is the shortest representation that round-trips exactly.
      fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{}\n", x.s, x.a, x.r, x.s_next,
                     x.absorbing ? 1 : 0);
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    }
  });
}

void SampleSet::Validate(const Domain& domain) const {
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (!std::isfinite(samples_[i].r)) {
      throw InvalidArgument(
          fmt::format("sample {}: reward r = {} is not finite", i, samples_[i].r));
    }
    const std::string broken = CheckAgainst(samples_[i], domain, false);
    if (!broken.empty()) throw InvalidArgument(fmt::format("sample {}: {}", i, broken));
  }
}

}  // namespace ggk
