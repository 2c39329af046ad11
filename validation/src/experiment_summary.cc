#include "ggk/validation/experiment_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace ggk {
namespace {

double Mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

double StdDev(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = Mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

// Empty for a quantity the domain does not define.
std::string Optional(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

}  // namespace

std::vector<SummaryRow> Summarize(const std::vector<TrialRecord>& records) {
  using GroupKey = std::tuple<std::string, std::string, double, int>;
  std::map<GroupKey, std::vector<const TrialRecord*>> groups;
  std::vector<GroupKey> order;
  for (const TrialRecord& r : records) {
    const GroupKey key{r.goal, r.method, r.sigma, r.kernels};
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
    std::tie(row.goal, row.method, row.sigma, row.kernels) = key;
    row.trials = static_cast<int>(group.size());
    const double root_n = std::sqrt(static_cast<double>(row.trials));
    // Mean, standard deviation and standard error of a column, or NaN (written empty) when the
    // domain does not define it in some trial.
    const auto stats = [&](double TrialRecord::*member, double* mean, double* std, double* se) {
      const std::vector<double> x = column(member);
      if (std::any_of(x.begin(), x.end(), [](double v) { return std::isnan(v); })) return;
      *mean = Mean(x);
      if (std != nullptr) *std = StdDev(x);
      if (se != nullptr) *se = StdDev(x) / root_n;
    };
    stats(&TrialRecord::mse, &row.mse_mean, &row.mse_std, &row.mse_se);
    stats(&TrialRecord::fraction_optimal, &row.optimal_mean, &row.optimal_std, &row.optimal_se);
    stats(&TrialRecord::fraction_locally_optimal, &row.local_mean, nullptr, nullptr);
    stats(&TrialRecord::success_rate, &row.success_mean, &row.success_std, &row.success_se);
    stats(&TrialRecord::test_score, &row.test_score_mean, &row.test_score_std, &row.test_score_se);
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
  std::string out =
      "goal,method,sigma,kernels,trials,mse_mean,mse_std,mse_se,fraction_optimal_mean,"
      "fraction_optimal_std,fraction_optimal_se,fraction_locally_optimal_mean,success_rate_mean,"
      "success_rate_std,success_rate_se,test_score_mean,test_score_std,test_score_se,"
      "total_ms_mean,basis_ms_mean,lspi_ms_mean,tuned_sigma_mean,tune_ms_mean\n";
  for (const SummaryRow& r : rows) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                       r.goal, r.method, r.sigma, r.kernels, r.trials, Optional(r.mse_mean),
                       Optional(r.mse_std), Optional(r.mse_se), Optional(r.optimal_mean),
                       Optional(r.optimal_std), Optional(r.optimal_se), Optional(r.local_mean),
                       Optional(r.success_mean), Optional(r.success_std), Optional(r.success_se),
                       Optional(r.test_score_mean), Optional(r.test_score_std),
                       Optional(r.test_score_se), r.total_ms_mean, r.basis_ms_mean, r.lspi_ms_mean,
                       r.tuned_sigma_mean, r.tune_ms_mean);
  }
  return out;
}

}  // namespace ggk
