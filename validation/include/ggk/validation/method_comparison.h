#pragma once
/// \file
/// Two methods of one experiment compared on one metric at every number of kernels: the paired
/// test on the trials both ran (the runner gives every method of a trial the same samples), or
/// Welch's t when no trial is shared (`ggk compare`, the reports' verdicts).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/validation/statistics.h"
#include "ggk/validation/trial_table.h"

namespace ggk {

/// Rows of trials.csv for one method: its name, optionally one width and one goal convention.
struct MethodSelector {
  std::string method;
  std::optional<double> sigma;
  std::string goal;
  /// "GGK" or "GGK:5" (method, width).
  /// \throws InvalidArgument for an empty name or a width that is not a positive number.
  static MethodSelector Parse(std::string_view text);
  std::string ToString() const;
};

struct KernelComparison {
  /// The number of kernels, or 0 for the pooled row (CompareMethods with pool).
  int kernels = 0;
  Comparison comparison;
};

/// The metric's column (SummaryMetrics: mse, fraction_optimal, fraction_locally_optimal,
/// success_rate, test_score; or a time: total_ms, graph_ms, basis_ms, lspi_ms), A against B at each
/// number of kernels both have, ascending. \throws InvalidArgument when the metric is unknown, a
/// selector matches no row or several
///   widths (give one), the metric is empty for a selected row (not defined on the domain), or a
///   number of kernels has fewer than two trials on a side.
/// With `pool`, one row (kernels 0) instead: each trial's metric averaged over the numbers of
/// kernels both methods ran, then the paired test on those trial means; one test per claim, so
/// no multiplicity across p.
std::vector<KernelComparison> CompareMethods(const std::vector<TrialRecord>& records,
                                             const MethodSelector& a, const MethodSelector& b,
                                             std::string_view metric, double confidence = 0.95,
                                             bool pool = false);

}  // namespace ggk
