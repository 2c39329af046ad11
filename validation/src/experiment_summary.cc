#include "ggk/validation/experiment_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "ggk/validation/statistics.h"

namespace ggk {
namespace {

// Empty for a quantity the domain does not define.
std::string Optional(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

MetricSummary Describe(const std::vector<double>& x) {
  MetricSummary m;
  if (x.empty() || std::any_of(x.begin(), x.end(), [](double v) { return std::isnan(v); }))
    return m;
  m.mean = Mean(x);
  m.std = SampleStdDev(x);
  m.se = m.std / std::sqrt(static_cast<double>(x.size()));
  m.median = Percentile(x, 0.5);
  m.p10 = Percentile(x, 0.1);
  m.p90 = Percentile(x, 0.9);
  return m;
}

}  // namespace

const std::vector<SummaryMetric>& SummaryMetrics() {
  static const std::vector<SummaryMetric> metrics = {
      {"mse", &SummaryRow::mse, &TrialRecord::mse},
      {"fraction_optimal", &SummaryRow::fraction_optimal, &TrialRecord::fraction_optimal},
      {"fraction_locally_optimal", &SummaryRow::fraction_locally_optimal,
       &TrialRecord::fraction_locally_optimal},
      {"success_rate", &SummaryRow::success_rate, &TrialRecord::success_rate},
      {"test_score", &SummaryRow::test_score, &TrialRecord::test_score},
  };
  return metrics;
}

std::vector<SummaryRow> Summarize(const std::vector<TrialRecord>& records) {
  using GroupKey = std::tuple<std::string, std::string, double, int, int>;
  std::map<GroupKey, std::vector<const TrialRecord*>> groups;
  std::vector<GroupKey> order;
  for (const TrialRecord& r : records) {
    const GroupKey key{r.goal, r.method, r.sigma, r.kernels, r.walks};
    auto [it, inserted] = groups.try_emplace(key);
    if (inserted) order.push_back(key);
    it->second.push_back(&r);
  }
  std::vector<SummaryRow> summary;
  for (const GroupKey& key : order) {
    const auto& group = groups[key];
    const auto column = [&](double TrialRecord::*member) {
      std::vector<double> x;
      for (const TrialRecord* r : group) x.push_back(r->*member);
      return x;
    };
    SummaryRow row;
    std::tie(row.goal, row.method, row.sigma, row.kernels, row.walks) = key;
    row.trials = static_cast<int>(group.size());
    for (const SummaryMetric& m : SummaryMetrics()) row.*m.summary = Describe(column(m.record));
    for (const TrialRecord* r : group) row.flagged += r->flags.empty() ? 0 : 1;
    row.total_ms_mean = Mean(column(&TrialRecord::total_ms));
    row.basis_ms_mean = Mean(column(&TrialRecord::basis_ms));
    row.lspi_ms_mean = Mean(column(&TrialRecord::lspi_ms));
    row.tuned_sigma_mean = Mean(column(&TrialRecord::tuned_sigma));
    row.tune_ms_mean = Mean(column(&TrialRecord::tune_ms));
    summary.push_back(row);
  }
  return summary;
}

std::string SummaryCsv(const std::vector<SummaryRow>& rows) {
  std::string out = "goal,method,sigma,kernels,walks,trials";
  for (const SummaryMetric& m : SummaryMetrics()) {
    for (const char* stat : {"mean", "std", "se", "median", "p10", "p90"})
      out += fmt::format(",{}_{}", m.name, stat);
  }
  out += ",flagged,total_ms_mean,basis_ms_mean,lspi_ms_mean,tuned_sigma_mean,tune_ms_mean\n";
  for (const SummaryRow& r : rows) {
    out +=
        fmt::format("{},{},{},{},{},{}", r.goal, r.method, r.sigma, r.kernels, r.walks, r.trials);
    for (const SummaryMetric& m : SummaryMetrics()) {
      const MetricSummary& s = r.*m.summary;
      for (double v : {s.mean, s.std, s.se, s.median, s.p10, s.p90}) {
        out += ',';
        out += Optional(v);
      }
    }
    out += fmt::format(",{},{},{},{},{},{}\n", r.flagged, r.total_ms_mean, r.basis_ms_mean,
                       r.lspi_ms_mean, r.tuned_sigma_mean, r.tune_ms_mean);
  }
  return out;
}

}  // namespace ggk
