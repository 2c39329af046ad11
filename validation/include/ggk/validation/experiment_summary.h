#pragma once
/// \file
/// summary.csv: trials.csv aggregated per goal convention, method, sigma and p.

#include <cmath>
#include <string>
#include <vector>

#include "ggk/validation/trial_table.h"

namespace ggk {

/// One metric over the trials of a summary row. Standard deviations are sample ones (n - 1);
/// se = std / sqrt(n); percentiles interpolate linearly (Percentile). Every field is NaN, written
/// empty, when the domain does not define the metric in some trial (the exact-solution metrics on
/// continuous domains, the success rate on mazes, the test score on finite domains).
struct MetricSummary {
  double mean = NAN, std = NAN, se = NAN, median = NAN, p10 = NAN, p90 = NAN;
};

/// One row of summary.csv.
struct SummaryRow {
  std::string goal;
  std::string method;
  double sigma = 0.0;
  int kernels = 0;
  /// The walks learned from (a learning-curve budget, or the config's walks).
  int walks = 0;
  int trials = 0;
  MetricSummary mse, fraction_optimal, fraction_locally_optimal, success_rate, test_score;
  /// Trials with at least one diagnostic flag (TrialRecord::flags): read the means beside it.
  int flagged = 0;
  double total_ms_mean = 0, basis_ms_mean = 0, lspi_ms_mean = 0;
  /// Tuned methods: mean tuned width and tuning time.
  double tuned_sigma_mean = 0, tune_ms_mean = 0;
};

/// The metrics of summary.csv, in column order, with their member in SummaryRow and TrialRecord:
/// each gives the columns <name>_mean, _std, _se, _median, _p10 and _p90.
struct SummaryMetric {
  const char* name;
  MetricSummary SummaryRow::*summary;
  double TrialRecord::*record;
};
const std::vector<SummaryMetric>& SummaryMetrics();

/// Groups `records` by (goal, method, sigma, kernels), in order of first appearance.
std::vector<SummaryRow> Summarize(const std::vector<TrialRecord>& records);

/// summary.csv's text: a header line, then one line per row.
std::string SummaryCsv(const std::vector<SummaryRow>& rows);

}  // namespace ggk
