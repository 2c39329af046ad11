#include "ggk/core/continuous_sample_set.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/atomic_file.h"
#include "ggk/core/csv_reader.h"
#include "ggk/core/error.h"

namespace ggk {

ContinuousSampleSet::ContinuousSampleSet(int dimension, int num_actions)
    : dimension_(dimension), num_actions_(num_actions) {
  if (dimension < 1 || dimension > kMaxDimension) {
    throw InvalidArgument(fmt::format("ContinuousSampleSet: dimension = {} is outside [1, {}]",
                                      dimension, kMaxDimension));
  }
  if (num_actions < 1 || num_actions > kMaxActions) {
    throw InvalidArgument(fmt::format("ContinuousSampleSet: num_actions = {} is outside [1, {}]",
                                      num_actions, kMaxActions));
  }
}

void ContinuousSampleSet::Add(const Eigen::Ref<const Eigen::VectorXd>& s, ActionId a, double r,
                              const Eigen::Ref<const Eigen::VectorXd>& s_next, bool terminal) {
  const std::size_t i = size();
  if (s.size() != dimension_ || s_next.size() != dimension_) {
    throw InvalidArgument(fmt::format("sample {}: states have {} and {} components, expected {}", i,
                                      s.size(), s_next.size(), dimension_));
  }
  if (a < 0 || a >= num_actions_) {
    throw InvalidArgument(
        fmt::format("sample {}: action a = {} is outside [0, {})", i, a, num_actions_));
  }
  if (!std::isfinite(r))
    throw InvalidArgument(fmt::format("sample {}: r = {} is not finite", i, r));
  if (!s.allFinite() || !s_next.allFinite())
    throw InvalidArgument(fmt::format("sample {}: a state component is not finite", i));
  const double magnitude = std::max(s.cwiseAbs().maxCoeff(), s_next.cwiseAbs().maxCoeff());
  if (magnitude > kMaxCoordinate) {
    throw InvalidArgument(fmt::format("sample {}: a state component is {:g}, outside {}", i,
                                      magnitude, kCoordinateRule));
  }
  states_.insert(states_.end(), s.data(), s.data() + dimension_);
  next_states_.insert(next_states_.end(), s_next.data(), s_next.data() + dimension_);
  actions_.push_back(a);
  rewards_.push_back(r);
  terminal_.push_back(terminal ? 1 : 0);
}

ContinuousSampleSet::StateMatrix ContinuousSampleSet::Rows(const std::vector<double>& flat) const {
  return Eigen::Map<const StateMatrix>(flat.data(), static_cast<Eigen::Index>(size()), dimension_);
}

std::string ContinuousSampleSet::Header(int dimension) {
  std::string header;
  for (int k = 0; k < dimension; ++k) header += fmt::format("s{},", k);
  header += "a,r";
  for (int k = 0; k < dimension; ++k) header += fmt::format(",t{}", k);
  return header + ",terminal";
}

ContinuousSampleSet ContinuousSampleSet::ReadCsv(const std::string& path, int min_actions) {
  if (min_actions < 0 || min_actions > kMaxActions) {
    throw InvalidArgument(fmt::format("--actions {} is outside [1, {}]", min_actions, kMaxActions));
  }
  CsvReader reader(path);
  if (!reader.NextRow()) {
    throw ParseError(path, 1, 1,
                     "file is empty; expected the header s0,...,s{d-1},a,r,t0,...,t{d-1},terminal");
  }
  const int fields = reader.num_fields();
  const int d = (fields - 3) / 2;
  if (fields < 5 || (fields - 3) % 2 != 0 || d > kMaxDimension) {
    reader.Fail(0, fmt::format("the header has {} columns; a header for d-dimensional states has "
                               "2 d + 3 (s0,...,s{{d-1}},a,r,t0,...,t{{d-1}},terminal), d from 1 "
                               "to {}",
                               fields, kMaxDimension));
  }
  for (int i = 0; i < fields; ++i) {
    std::string expected;
    if (i < d) {
      expected = fmt::format("s{}", i);
    } else if (i == d) {
      expected = "a";
    } else if (i == d + 1) {
      expected = "r";
    } else if (i < 2 * d + 2) {
      expected = fmt::format("t{}", i - d - 2);
    } else {
      expected = "terminal";
    }
    if (reader.field(i) != expected) {
      reader.Fail(i, fmt::format("header column {} is '{}', expected '{}' (the header for d = {} "
                                 "is {})",
                                 i + 1, reader.field(i), expected, d, Header(d)));
    }
  }
  ContinuousSampleSet set(d, kMaxActions);
  int largest = -1;
  Eigen::VectorXd s(d);
  Eigen::VectorXd t(d);
  std::vector<std::string> s_names;
  std::vector<std::string> t_names;
  for (int k = 0; k < d; ++k) {
    s_names.push_back(fmt::format("s{}", k));
    t_names.push_back(fmt::format("t{}", k));
  }
  while (reader.NextRow()) {
    if (reader.num_fields() != fields) {
      throw ParseError(path, reader.line(), 1,
                       fmt::format("row has {} fields, expected {} ({})", reader.num_fields(),
                                   fields, Header(d)));
    }
    for (int k = 0; k < d; ++k) {
      s[k] = reader.Double(k, s_names[k], kMaxCoordinate, kCoordinateRule);
      t[k] = reader.Double(d + 2 + k, t_names[k], kMaxCoordinate, kCoordinateRule);
    }
    const std::int64_t a = reader.Int(d, "a");
    if (a < 0 || a >= kMaxActions) {
      reader.Fail(d,
                  fmt::format("field 'a' = {} must be an action index in [0, {})", a, kMaxActions));
    }
    // A count of actions that the file exceeds is a mistake, not a lower bound to ignore.
    if (min_actions > 0 && a >= min_actions) {
      reader.Fail(d, fmt::format("field 'a' = {} is not an action of the {} given (--actions); "
                                 "give at least {}",
                                 a, min_actions, a + 1));
    }
    const double r = reader.Double(d + 1, "r");
    const std::int64_t flag = reader.Int(2 * d + 2, "terminal");
    if (flag != 0 && flag != 1)
      reader.Fail(2 * d + 2, fmt::format("field 'terminal' = {} must be 0 or 1", flag));
    set.Add(s, static_cast<ActionId>(a), r, t, flag == 1);
    largest = std::max(largest, static_cast<int>(a));
  }
  if (set.empty()) throw ParseError(path, 2, 1, "the file holds no samples, only the header");
  set.num_actions_ = std::max(largest + 1, min_actions);
  return set;
}

void ContinuousSampleSet::WriteCsv(const std::string& path) const {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << Header(dimension_) << '\n';
    fmt::memory_buffer buffer;
    for (std::size_t i = 0; i < size(); ++i) {
      buffer.clear();
      auto it = std::back_inserter(buffer);
      for (int k = 0; k < dimension_; ++k) fmt::format_to(it, "{},", state(i)[k]);
      fmt::format_to(it, "{},{}", actions_[i], rewards_[i]);
      for (int k = 0; k < dimension_; ++k) fmt::format_to(it, ",{}", next_state(i)[k]);
      fmt::format_to(it, ",{}\n", terminal_[i]);
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    }
  });
}

ContinuousSampleSet::StateMatrix ContinuousSampleSet::ReadStatesCsv(const std::string& path,
                                                                    int d) {
  if (d < 1 || d > kMaxDimension)
    throw InvalidArgument(
        fmt::format("states of {} components: must be 1 to {}", d, kMaxDimension));
  CsvReader reader(path);
  std::string header;
  for (int k = 0; k < d; ++k) header += fmt::format("{}s{}", k > 0 ? "," : "", k);
  if (!reader.NextRow())
    throw ParseError(path, 1, 1, fmt::format("file is empty; expected the header {}", header));
  if (reader.num_fields() != d) {
    reader.Fail(0, fmt::format("the header has {} columns; the model's states have {} ({})",
                               reader.num_fields(), d, header));
  }
  std::vector<std::string> names;
  for (int k = 0; k < d; ++k) {
    names.push_back(fmt::format("s{}", k));
    if (reader.field(k) != names.back()) {
      reader.Fail(k, fmt::format("header column {} is '{}', expected '{}' (the header is {})",
                                 k + 1, Printable(reader.field(k)), names.back(), header));
    }
  }
  std::vector<double> values;
  while (reader.NextRow()) {
    if (reader.num_fields() != d) {
      throw ParseError(
          path, reader.line(), 1,
          fmt::format("row has {} fields, expected {} ({})", reader.num_fields(), d, header));
    }
    for (int k = 0; k < d; ++k) {
      values.push_back(reader.Double(k, names[k], kMaxCoordinate, kCoordinateRule));
    }
  }
  if (values.empty()) throw ParseError(path, 2, 1, "the file holds no states, only the header");
  return Eigen::Map<const StateMatrix>(values.data(), static_cast<Eigen::Index>(values.size() / d),
                                       d);
}

}  // namespace ggk
