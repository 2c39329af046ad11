// trials.csv: the column table shared by the writer, the reader and the summary.

#include "ggk/validation/trial_table.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "ggk/core/csv_reader.h"
#include "ggk/core/error.h"
#include "ggk/validation/trial_diagnostics.h"

namespace ggk {
namespace {

struct Column {
  TrialColumn doc;
  std::function<std::string(const TrialRecord&)> format;
  std::function<void(const CsvReader&, int, TrialRecord&)> parse;
};

// Numbers are read back exactly as written; inf and nan are values here (a run may diverge and
// the table must say so), unlike in input files.
// Each column's range: a row edited (or damaged) into an impossible value, a fraction of 1.5,
// is not a trial to merge; the runner then runs that trial again and says why.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};
constexpr Range kAny;
constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity()};
constexpr Range kFraction{0.0, 1.0};

double ParseDouble(const CsvReader& in, int i, std::string_view name, Range range) {
  const std::string_view text = in.field(i);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    in.Fail(i, fmt::format("column '{}' = '{}' is not a number", name, Printable(text)));
  if (value < range.lo || value > range.hi) {  // NaN passes: a diverged run's value
    in.Fail(i, fmt::format("column '{}' = {} is outside [{:g}, {:g}]", name, Printable(text),
                           range.lo, range.hi));
  }
  return value;
}

int ParseInt(const CsvReader& in, int i, std::string_view name, Range range) {
  const std::int64_t v = in.Int(i, name);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    in.Fail(i, fmt::format("column '{}' = {} is out of range", name, v));
  if (static_cast<double>(v) < range.lo || static_cast<double>(v) > range.hi)
    in.Fail(i,
            fmt::format("column '{}' = {} is outside [{:g}, {:g}]", name, v, range.lo, range.hi));
  return static_cast<int>(v);
}

template <typename Member>
Column Real(std::string_view name, Member TrialRecord::*member, Range range, bool timing = false) {
  return {{name, timing},
          [member](const TrialRecord& r) { return fmt::format("{}", r.*member); },
          [member, name, range](const CsvReader& in, int i, TrialRecord& r) {
            r.*member = ParseDouble(in, i, name, range);
          }};
}

// A real that is not defined for every domain: NaN is written as an empty field and read back.
Column OptionalReal(std::string_view name, double TrialRecord::*member, Range range) {
  return {{name, false},
          [member](const TrialRecord& r) {
            return std::isnan(r.*member) ? std::string() : fmt::format("{}", r.*member);
          },
          [member, name, range](const CsvReader& in, int i, TrialRecord& r) {
            r.*member = in.field(i).empty() ? std::numeric_limits<double>::quiet_NaN()
                                            : ParseDouble(in, i, name, range);
          }};
}

Column Integer(std::string_view name, int TrialRecord::*member, Range range = kNonNegative) {
  return {{name, false},
          [member](const TrialRecord& r) { return fmt::format("{}", r.*member); },
          [member, name, range](const CsvReader& in, int i, TrialRecord& r) {
            r.*member = ParseInt(in, i, name, range);
          }};
}

Column Text(std::string_view name, std::string TrialRecord::*member) {
  return {{name, false},
          [member](const TrialRecord& r) { return r.*member; },
          [member](const CsvReader& in, int i, TrialRecord& r) {
            r.*member = std::string(in.field(i));
          }};
}

const std::vector<Column>& Columns() {
  static const std::vector<Column> columns = {
      Integer("trial", &TrialRecord::trial),
      Text("goal", &TrialRecord::goal),
      Text("method", &TrialRecord::method),
      Text("basis", &TrialRecord::basis),
      Text("extension", &TrialRecord::extension),
      Real("sigma", &TrialRecord::sigma, kNonNegative),
      Integer("kernels", &TrialRecord::kernels),
      Integer("features", &TrialRecord::features),
      Integer("walks", &TrialRecord::walks),
      // Empty for continuous domains, which have no exact solution to compare with.
      OptionalReal("mse", &TrialRecord::mse, kNonNegative),
      OptionalReal("fraction_optimal", &TrialRecord::fraction_optimal, kFraction),
      OptionalReal("fraction_locally_optimal", &TrialRecord::fraction_locally_optimal, kFraction),
      OptionalReal("success_rate", &TrialRecord::success_rate, kFraction),
      OptionalReal("test_score", &TrialRecord::test_score, kAny),
      Integer("iterations", &TrialRecord::iterations),
      Text("termination", &TrialRecord::termination),
      Integer("rank", &TrialRecord::rank),
      {{"fallback", false},
       [](const TrialRecord& r) { return std::string(r.fallback ? "1" : "0"); },
       [](const CsvReader& in, int i, TrialRecord& r) {
         const std::string_view t = in.field(i);
         if (t != "0" && t != "1")
           in.Fail(i, fmt::format("column 'fallback' = '{}' must be 0 or 1", Printable(t)));
         r.fallback = t == "1";
       }},
      OptionalReal("condition", &TrialRecord::condition, kNonNegative),
      Text("flags", &TrialRecord::flags),
      Real("graph_ms", &TrialRecord::graph_ms, kNonNegative, true),
      Real("basis_ms", &TrialRecord::basis_ms, kNonNegative, true),
      Real("lspi_ms", &TrialRecord::lspi_ms, kNonNegative, true),
      Real("total_ms", &TrialRecord::total_ms, kNonNegative, true),
      Real("tuned_sigma", &TrialRecord::tuned_sigma, kNonNegative),
      Real("tune_ms", &TrialRecord::tune_ms, kNonNegative, true),
      Integer("goals_entered", &TrialRecord::goals_entered),
  };
  return columns;
}

}  // namespace

TrialRecord TrialRecord::Of(int trial, std::string goal, const MethodSpec& method, double sigma,
                            int kernels, const TrialResult& result) {
  TrialRecord r;
  r.trial = trial;
  r.goal = std::move(goal);
  r.method = method.name;
  r.basis = ToString(method.basis.type);
  r.extension = ToString(method.extension);
  r.sigma = sigma;
  r.kernels = kernels;
  r.features = result.num_features;
  r.mse = result.metrics.mse;
  r.fraction_optimal = result.metrics.fraction_optimal;
  r.fraction_locally_optimal = result.metrics.fraction_locally_optimal;
  r.success_rate = result.metrics.success_rate;
  r.iterations = result.lspi_iterations;
  r.termination = ToString(result.termination);
  r.rank = result.rank;
  r.fallback = result.fallback_used;
  r.condition = result.condition;
  r.flags = JoinFlags(result.flags);
  r.graph_ms = result.graph_ms;
  r.basis_ms = result.basis_ms;
  r.lspi_ms = result.lspi_ms;
  r.total_ms = result.total_ms;
  r.tuned_sigma = result.tuned_sigma;
  r.tune_ms = result.tune_ms;
  r.goals_entered = result.goals_entered;
  return r;
}

const std::vector<TrialColumn>& TrialColumns() {
  static const std::vector<TrialColumn> docs = [] {
    std::vector<TrialColumn> out;
    for (const Column& c : Columns()) out.push_back(c.doc);
    return out;
  }();
  return docs;
}

std::string TrialHeader() {
  std::string out;
  for (const Column& c : Columns()) {
    if (!out.empty()) out += ',';
    out += c.doc.name;
  }
  return out;
}

std::string FormatTrialRecord(const TrialRecord& record) {
  std::string out;
  for (const Column& c : Columns()) {
    if (!out.empty()) out += ',';
    out += c.format(record);
  }
  return out + "\n";
}

std::vector<TrialRecord> ReadTrialFile(const std::string& path) {
  CsvReader in(path);
  if (!in.NextRow()) throw ParseError(path, 0, 0, "is empty: a trials file starts with a header");
  const std::vector<Column>& columns = Columns();
  const int width = static_cast<int>(columns.size());
  if (in.num_fields() != width) {
    in.Fail(0, fmt::format("the header has {} columns; a trials file has {} ({})", in.num_fields(),
                           width, Printable(TrialHeader(), 80)));
  }
  for (int i = 0; i < width; ++i) {
    if (in.field(i) != columns[i].doc.name) {
      in.Fail(i, fmt::format("header column {} is '{}', expected '{}'", i + 1,
                             Printable(in.field(i)), columns[i].doc.name));
    }
  }
  std::vector<TrialRecord> records;
  while (in.NextRow()) {
    if (in.num_fields() != width)
      in.Fail(0, fmt::format("a row has {} fields; a trials row has {}", in.num_fields(), width));
    TrialRecord r;
    for (int i = 0; i < width; ++i) columns[i].parse(in, i, r);
    records.push_back(std::move(r));
  }
  return records;
}

std::optional<std::vector<TrialRecord>> ReadCompleteTrialFile(const std::string& path, int trial,
                                                              int expected_rows,
                                                              std::string* reason) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    if (reason) *reason = "missing";
    return std::nullopt;
  }
  try {
    std::vector<TrialRecord> records = ReadTrialFile(path);
    if (static_cast<int>(records.size()) != expected_rows) {
      if (reason)
        *reason = fmt::format("{} rows where the config makes {}", records.size(), expected_rows);
      return std::nullopt;
    }
    for (const TrialRecord& r : records) {
      if (r.trial != trial) {
        if (reason) *reason = fmt::format("holds a row of trial {}", r.trial);
        return std::nullopt;
      }
    }
    return records;
  } catch (const ParseError& e) {
    if (reason) *reason = e.what();
    return std::nullopt;
  }
}

}  // namespace ggk
