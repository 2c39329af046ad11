#include "ggk/validation/tuning_benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "ggk/validation/statistics.h"

namespace ggk {

std::string TuningSplit(const std::string& config_name) {
  if (config_name.rfind("tuning-design-", 0) == 0) return "design";
  if (config_name.rfind("tuning-heldout-", 0) == 0) return "heldout";
  return "paper";
}

std::vector<TuningBenchmarkSummary> SummarizeTuningBenchmark(
    const std::vector<TuningBenchmarkRow>& rows) {
  using Key = std::tuple<std::string, std::string, int>;
  std::vector<Key> order;
  std::map<Key, std::vector<const TuningBenchmarkRow*>> groups;
  for (const TuningBenchmarkRow& r : rows) {
    const Key key{r.split, r.comparison.method, r.comparison.kernels};
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::vector<TuningBenchmarkSummary> out;
  for (const Key& key : order) {
    const auto& g = groups[key];
    TuningBenchmarkSummary s;
    std::tie(s.split, s.method, s.kernels) = key;
    s.layouts = static_cast<int>(g.size());
    std::vector<double> shares;
    s.min_share = g.front()->comparison.share;
    s.worst_layout = g.front()->layout;
    for (const TuningBenchmarkRow* r : g) {
      const double share = r->comparison.share;
      shares.push_back(share);
      s.mean_share += share / static_cast<double>(g.size());
      s.mean_lspi_runs += r->comparison.tune_in_lspi_runs / static_cast<double>(g.size());
      s.mean_tuned_optimal += r->comparison.tuned.mean / static_cast<double>(g.size());
      s.mean_best_optimal += r->comparison.best.mean / static_cast<double>(g.size());
      if (share < kTuningFloorShare) ++s.below_80;
      if (share < s.min_share) {
        s.min_share = share;
        s.worst_layout = r->layout;
      }
    }
    s.median_share = Percentile(shares, 0.5);
    if (shares.size() >= 2) {
      const double df = static_cast<double>(shares.size() - 1);
      const double half = StudentTQuantile(0.975, df) * SampleStdDev(shares) /
                          std::sqrt(static_cast<double>(shares.size()));
      s.share_low = s.mean_share - half;
      s.share_high = s.mean_share + half;
    } else {
      s.share_low = s.share_high = std::numeric_limits<double>::quiet_NaN();
    }
    if (s.share_low >= kTuningMeanShareTarget) {
      s.mean_verdict = "met";
    } else if (s.share_high < kTuningMeanShareTarget) {
      s.mean_verdict = "missed";
    } else {
      s.mean_verdict = "inconclusive";
    }
    out.push_back(s);
  }
  return out;
}

std::string TuningBenchmarkCsv(const std::vector<TuningBenchmarkRow>& rows) {
  std::string text =
      "layout,split,method,kernels,best_sigma,best_optimal,tuned_sigma,tuned_optimal,share,"
      "tune_in_lspi_runs\n";
  for (const TuningBenchmarkRow& r : rows) {
    const TuningComparison& c = r.comparison;
    text += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.layout, r.split, c.method, c.kernels,
                        c.best_sigma, c.best.mean, c.tuned_sigma, c.tuned.mean, c.share,
                        c.tune_in_lspi_runs);
  }
  return text;
}

std::string TuningBenchmarkSummaryCsv(const std::vector<TuningBenchmarkSummary>& summary) {
  std::string text =
      "split,method,kernels,layouts,mean_share,share_low,share_high,mean_verdict,median_share,"
      "min_share,worst_layout,below_80,mean_lspi_runs,mean_tuned_optimal,mean_best_optimal\n";
  for (const TuningBenchmarkSummary& s : summary) {
    text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.split, s.method,
                        s.kernels, s.layouts, s.mean_share, s.share_low, s.share_high,
                        s.mean_verdict, s.median_share, s.min_share, s.worst_layout, s.below_80,
                        s.mean_lspi_runs, s.mean_tuned_optimal, s.mean_best_optimal);
  }
  return text;
}

}  // namespace ggk
