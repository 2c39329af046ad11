#include "ggk/validation/policy_error_record.h"

#include <fmt/format.h>

#include <charconv>
#include <tuple>

#include "ggk/core/atomic_file.h"
#include "ggk/core/csv_reader.h"
#include "ggk/core/error.h"

namespace ggk {
namespace {

constexpr int kColumns = 7;
const char* const kNames[kColumns] = {
    "trial", "goal", "method", "sigma", "kernels", "not_optimal", "not_locally_optimal"};

std::string JoinStates(const std::vector<StateId>& states) {
  std::string out;
  for (StateId s : states) {
    if (!out.empty()) out += ' ';
    out += std::to_string(s);
  }
  return out;
}

std::vector<StateId> ParseStates(const CsvReader& in, int i, int num_states) {
  std::vector<StateId> out;
  const std::string_view text = in.field(i);
  if (text.empty()) return out;
  for (std::size_t at = 0;;) {
    const std::size_t space = text.find(' ', at);
    const std::string_view token =
        text.substr(at, space == std::string_view::npos ? std::string_view::npos : space - at);
    StateId s = 0;
    const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), s);
    if (token.empty() || ec != std::errc() || stop != token.data() + token.size()) {
      in.Fail(i, fmt::format("column '{}': '{}' is not a state id (ids are separated by one space)",
                             kNames[i], Printable(token)));
    }
    if (s < 0 || s >= num_states) {
      in.Fail(i, fmt::format("column '{}': state {} is outside [0, {})", kNames[i], s, num_states));
    }
    if (!out.empty() && s <= out.back()) {
      in.Fail(i, fmt::format("column '{}': states must be ascending and distinct ({} after {})",
                             kNames[i], s, out.back()));
    }
    out.push_back(s);
    if (space == std::string_view::npos) break;
    at = space + 1;
  }
  return out;
}

}  // namespace

PolicyErrorRecord PolicyErrorRecord::Of(int trial, std::string goal, std::string method,
                                        double sigma, int kernels, const PolicyMetrics& metrics) {
  return {trial,   std::move(goal),     std::move(method),          sigma,
          kernels, metrics.not_optimal, metrics.not_locally_optimal};
}

std::string PolicyErrorHeader() {
  std::string out;
  for (const char* name : kNames) {
    if (!out.empty()) out += ',';
    out += name;
  }
  return out;
}

std::string FormatPolicyErrorRecord(const PolicyErrorRecord& r) {
  return fmt::format("{},{},{},{},{},{},{}\n", r.trial, r.goal, r.method, r.sigma, r.kernels,
                     JoinStates(r.not_optimal), JoinStates(r.not_locally_optimal));
}

std::vector<PolicyErrorRecord> ReadPolicyErrorFile(const std::string& path, int num_states) {
  CsvReader in(path);
  if (!in.NextRow()) throw ParseError(path, 0, 0, "is empty: an errors file starts with a header");
  if (in.num_fields() != kColumns) {
    in.Fail(0, fmt::format("the header has {} columns; an errors file has {} ({})", in.num_fields(),
                           kColumns, PolicyErrorHeader()));
  }
  for (int i = 0; i < kColumns; ++i) {
    if (in.field(i) != kNames[i]) {
      in.Fail(i, fmt::format("header column {} is '{}', expected '{}'", i + 1,
                             Printable(in.field(i)), kNames[i]));
    }
  }
  std::vector<PolicyErrorRecord> records;
  while (in.NextRow()) {
    // A trailing empty list is an empty last field, which the reader keeps.
    if (in.num_fields() != kColumns) {
      in.Fail(0,
              fmt::format("a row has {} fields; an errors row has {}", in.num_fields(), kColumns));
    }
    PolicyErrorRecord r;
    const std::int64_t trial = in.Int(0, kNames[0]);
    if (trial < 0 || trial > std::numeric_limits<int>::max())
      in.Fail(0, fmt::format("column 'trial' = {} is out of range", trial));
    r.trial = static_cast<int>(trial);
    r.goal = std::string(in.field(1));
    r.method = std::string(in.field(2));
    r.sigma = in.Double(3, kNames[3]);
    const std::int64_t kernels = in.Int(4, kNames[4]);
    if (kernels < 0 || kernels > std::numeric_limits<int>::max())
      in.Fail(4, fmt::format("column 'kernels' = {} is out of range", kernels));
    r.kernels = static_cast<int>(kernels);
    r.not_optimal = ParseStates(in, 5, num_states);
    r.not_locally_optimal = ParseStates(in, 6, num_states);
    records.push_back(std::move(r));
  }
  return records;
}

void WritePolicyErrorMap(const std::string& path, const std::vector<PolicyErrorRecord>& records,
                         const std::map<std::string, const Domain*>& domains) {
  struct Counts {
    const Domain* domain = nullptr;
    int trials = 0;
    std::vector<int> not_optimal;
    std::vector<int> not_locally_optimal;
  };
  using Label = std::tuple<std::string, std::string, double, int>;
  std::vector<Label> order;
  std::map<Label, Counts> counts;
  for (const PolicyErrorRecord& r : records) {
    const auto domain = domains.find(r.goal);
    if (domain == domains.end()) {
      throw InvalidArgument(
          fmt::format("policy errors of goal convention '{}', which has no domain", r.goal));
    }
    const Label label{r.goal, r.method, r.sigma, r.kernels};
    auto [it, inserted] = counts.try_emplace(label);
    Counts& c = it->second;
    if (inserted) {
      order.push_back(label);
      c.domain = domain->second;
      c.not_optimal.assign(static_cast<std::size_t>(c.domain->num_states()), 0);
      c.not_locally_optimal.assign(c.not_optimal.size(), 0);
    }
    ++c.trials;
    for (const auto& [list, tally] : {std::pair{&r.not_optimal, &c.not_optimal},
                                      std::pair{&r.not_locally_optimal, &c.not_locally_optimal}}) {
      for (StateId s : *list) {
        if (s < 0 || s >= c.domain->num_states()) {
          throw InvalidArgument(fmt::format("policy errors name state {}, outside [0, {})", s,
                                            c.domain->num_states()));
        }
        ++(*tally)[static_cast<std::size_t>(s)];
      }
    }
  }
  const Domain* any = domains.empty() ? nullptr : domains.begin()->second;
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "goal,method,sigma,kernels,state,"
        << (any != nullptr ? any->CoordinateHeader() : std::string("x,y"))
        << ",trials,not_optimal,not_locally_optimal\n";
    for (const Label& label : order) {
      const Counts& c = counts.at(label);
      for (StateId s = 0; s < c.domain->num_states(); ++s) {
        if (c.domain->IsGoal(s)) continue;
        out << fmt::format("{},{},{},{},{},{},{},{},{}\n", std::get<0>(label), std::get<1>(label),
                           std::get<2>(label), std::get<3>(label), s, c.domain->CoordinateFields(s),
                           c.trials, c.not_optimal[static_cast<std::size_t>(s)],
                           c.not_locally_optimal[static_cast<std::size_t>(s)]);
      }
    }
  });
}

}  // namespace ggk
