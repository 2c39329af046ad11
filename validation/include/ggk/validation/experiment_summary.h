#pragma once
/// \file
/// summary.csv: trials.csv aggregated per goal convention, method, sigma and p.

#include <cmath>
#include <string>
#include <vector>

#include "ggk/validation/trial_table.h"

namespace ggk {

/// One row of summary.csv. Standard deviations are sample ones (n - 1); se = std / sqrt(n).
struct SummaryRow {
  std::string goal;
  std::string method;
  double sigma = 0.0;
  int kernels = 0;
  int trials = 0;
  /// Against the exact solution; NaN, written empty, for continuous domains.
  double mse_mean = NAN, mse_std = NAN, mse_se = NAN;
  double optimal_mean = NAN, optimal_std = NAN, optimal_se = NAN;
  double local_mean = NAN;
  /// Domains with a policy test (the arm); NaN, written empty, otherwise.
  double success_mean = NAN, success_std = NAN, success_se = NAN;
  /// Continuous domains with a test (the Khepera's exploration score); NaN, written empty,
  /// otherwise.
  double test_score_mean = NAN, test_score_std = NAN, test_score_se = NAN;
  double total_ms_mean = 0, basis_ms_mean = 0, lspi_ms_mean = 0;
  /// Tuned methods: mean tuned width and tuning time.
  double tuned_sigma_mean = 0, tune_ms_mean = 0;
};

/// Groups `records` by (goal, method, sigma, kernels), in order of first appearance.
std::vector<SummaryRow> Summarize(const std::vector<TrialRecord>& records);

/// summary.csv's text: a header line, then one line per row.
std::string SummaryCsv(const std::vector<SummaryRow>& rows);

}  // namespace ggk
