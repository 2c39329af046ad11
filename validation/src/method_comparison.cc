#include "ggk/validation/method_comparison.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "ggk/core/error.h"
#include "ggk/validation/experiment_summary.h"

namespace ggk {

MethodSelector MethodSelector::Parse(std::string_view text) {
  MethodSelector s;
  const std::size_t at = text.rfind('@');
  if (at != std::string_view::npos) {
    const std::string_view number = text.substr(at + 1);
    int kernels = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), kernels);
    if (number.empty() || ec != std::errc() || end != number.data() + number.size() ||
        kernels < 1) {
      throw InvalidArgument(fmt::format(
          "'{}': the number of kernels after '@' must be a positive integer", Printable(text)));
    }
    s.kernels = kernels;
    text = text.substr(0, at);
  }
  const std::size_t colon = text.find(':');
  s.method = std::string(text.substr(0, colon));
  if (s.method.empty())
    throw InvalidArgument(
        fmt::format("'{}' names no method: use METHOD, METHOD:SIGMA or METHOD@P", Printable(text)));
  if (colon != std::string_view::npos) {
    const std::string_view number = text.substr(colon + 1);
    double sigma = 0.0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), sigma);
    if (number.empty() || ec != std::errc() || end != number.data() + number.size() ||
        !(sigma > 0.0) || !std::isfinite(sigma)) {
      throw InvalidArgument(
          fmt::format("'{}': the width after ':' must be a positive number", Printable(text)));
    }
    s.sigma = sigma;
  }
  return s;
}

std::string MethodSelector::ToString() const {
  std::string out = sigma ? fmt::format("{}:{}", method, *sigma) : method;
  if (kernels) out += fmt::format("@{}", *kernels);
  return out;
}

std::vector<KernelComparison> CompareMethods(const std::vector<TrialRecord>& records,
                                             const MethodSelector& a, const MethodSelector& b,
                                             std::string_view metric,
                                             const ComparisonOptions& options) {
  const double confidence = options.confidence;
  const bool pool = options.pool;
  // The summary's metrics and the timing columns (Figure 10 compares times).
  struct Column {
    std::string name;
    double TrialRecord::*record;
  };
  std::vector<Column> columns;
  for (const SummaryMetric& m : SummaryMetrics()) columns.push_back({m.name, m.record});
  for (const auto& [name, member] :
       {std::pair{"total_ms", &TrialRecord::total_ms},
        std::pair{"graph_ms", &TrialRecord::graph_ms},
        std::pair{"basis_ms", &TrialRecord::basis_ms}, std::pair{"lspi_ms", &TrialRecord::lspi_ms}})
    columns.push_back({name, member});
  const auto find = [&](std::string_view name) {
    std::string names;
    for (const Column& c : columns) {
      if (c.name == name) return &c;
      if (!names.empty()) names += ", ";
      names += c.name;
    }
    throw InvalidArgument(fmt::format("metric '{}' is unknown: use {}", Printable(name), names));
  };
  const Column* column_a = find(metric);
  const Column* column_b = options.metric_b.empty() ? column_a : find(options.metric_b);
  // A number of kernels on one side applies to both unless the other names its own.
  MethodSelector sel_a = a;
  MethodSelector sel_b = b;
  if (!sel_a.kernels) sel_a.kernels = sel_b.kernels;
  if (!sel_b.kernels) sel_b.kernels = sel_a.kernels;
  // kernels -> trial -> value, for one selector.
  const auto select = [&](const MethodSelector& s, const Column* column) {
    std::map<int, std::map<int, double>> out;
    std::set<double> sigmas;
    std::set<std::string> goals;
    std::set<int> walks;
    for (const TrialRecord& r : records) {
      if (r.method != s.method || (!s.goal.empty() && r.goal != s.goal)) continue;
      if (s.sigma && r.sigma != *s.sigma) continue;
      if (s.kernels && r.kernels != *s.kernels) continue;
      if (s.walks && r.walks != *s.walks) continue;
      sigmas.insert(r.sigma);
      goals.insert(r.goal);
      walks.insert(r.walks);
      const double v = r.*column->record;
      if (std::isnan(v)) {
        throw InvalidArgument(
            fmt::format("{} has no {} (trial {}, p = {}): the metric is not "
                        "defined on this domain",
                        s.ToString(), column->name, r.trial, r.kernels));
      }
      out[r.kernels][r.trial] = v;
    }
    if (out.empty())
      throw InvalidArgument(fmt::format("no trial of {} in the table", s.ToString()));
    if (goals.size() > 1) {
      throw InvalidArgument(
          fmt::format("{} ran under {} goal conventions: give one with --goal, "
                      "for example --goal {}",
                      s.ToString(), goals.size(), *goals.begin()));
    }
    if (walks.size() > 1) {
      throw InvalidArgument(fmt::format(
          "{} ran at {} learning-curve budgets: give one with --walks, for example --walks {}",
          s.ToString(), walks.size(), *walks.begin()));
    }
    if (sigmas.size() > 1) {
      throw InvalidArgument(fmt::format("{} ran at {} widths: give one, for example {}:{}",
                                        s.ToString(), sigmas.size(), s.method, *sigmas.begin()));
    }
    return out;
  };
  const auto left = select(sel_a, column_a);
  auto right = select(sel_b, column_b);
  // Two different p: B's single row is paired with A's.
  const int kernels_b = sel_b.kernels.value_or(0);
  if (sel_a.kernels && *sel_a.kernels != kernels_b) {
    auto moved = std::move(right.begin()->second);
    right.clear();
    right[*sel_a.kernels] = std::move(moved);
  }
  const auto label_b = [&](int p) { return sel_b.kernels ? kernels_b : p; };
  if (pool) {
    // Trials that ran every shared number of kernels on both sides, averaged over them.
    std::vector<int> shared;
    for (const auto& [p, unused] : left) {
      if (right.count(p) > 0) shared.push_back(p);
    }
    if (shared.empty()) {
      throw InvalidArgument(
          fmt::format("{} and {} share no number of kernels", sel_a.ToString(), sel_b.ToString()));
    }
    std::vector<double> pa;
    std::vector<double> pb;
    for (const auto& [trial, unused] : left.at(shared.front())) {
      double sa = 0.0;
      double sb = 0.0;
      bool complete = true;
      for (int p : shared) {
        const auto ia = left.at(p).find(trial);
        const auto ib = right.at(p).find(trial);
        if (ia == left.at(p).end() || ib == right.at(p).end()) {
          complete = false;
          break;
        }
        sa += ia->second;
        sb += ib->second;
      }
      if (!complete) continue;
      pa.push_back(sa / static_cast<double>(shared.size()));
      pb.push_back(sb / static_cast<double>(shared.size()));
    }
    if (pa.size() < 2) {
      throw InvalidArgument(
          fmt::format("pooling over p needs at least 2 trials that ran every "
                      "shared p on both sides, not {}",
                      pa.size()));
    }
    return {KernelComparison{0, 0, ComparePaired(pa, pb, confidence)}};
  }
  std::vector<KernelComparison> result;
  for (const auto& [p, av] : left) {
    const auto it = right.find(p);
    if (it == right.end()) continue;
    const auto& bv = it->second;
    std::vector<double> pa;
    std::vector<double> pb;
    for (const auto& [trial, v] : av) {
      const auto match = bv.find(trial);
      if (match == bv.end()) continue;
      pa.push_back(v);
      pb.push_back(match->second);
    }
    KernelComparison k;
    k.kernels = p;
    k.kernels_b = label_b(p);
    if (pa.size() >= 2) {
      k.comparison = ComparePaired(pa, pb, confidence);
    } else {
      std::vector<double> xa;
      std::vector<double> xb;
      for (const auto& [t, v] : av) xa.push_back(v);
      for (const auto& [t, v] : bv) xb.push_back(v);
      if (xa.size() < 2 || xb.size() < 2) {
        throw InvalidArgument(
            fmt::format("p = {}: {} and {} have {} and {} trials; a comparison "
                        "needs at least 2 on each side",
                        p, sel_a.ToString(), sel_b.ToString(), xa.size(), xb.size()));
      }
      k.comparison = CompareWelch(xa, xb, confidence);
    }
    result.push_back(k);
  }
  if (result.empty()) {
    throw InvalidArgument(
        fmt::format("{} and {} share no number of kernels", sel_a.ToString(), sel_b.ToString()));
  }
  return result;
}

}  // namespace ggk
