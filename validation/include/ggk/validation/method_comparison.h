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

/// Rows of trials.csv for one method: its name, optionally one width, one number of kernels and
/// one goal convention.
struct MethodSelector {
  std::string method;
  std::optional<double> sigma;
  /// Only the rows of this number of kernels p.
  std::optional<int> kernels;
  std::string goal;
  /// Only the rows of this learning-curve budget (the walks column); required when the table
  /// holds several.
  std::optional<int> walks;
  /// "GGK", "GGK:5" (method, width), "GGK@10" (method, p) or "GGK:5@10".
  /// \throws InvalidArgument for an empty name, a width that is not a positive number or a p
  ///   that is not a positive integer.
  static MethodSelector Parse(std::string_view text);
  std::string ToString() const;
};

/// How CompareMethods compares (a struct of its own so that it can be a default argument).
struct ComparisonOptions {
  /// The interval's level.
  double confidence = 0.95;
  /// One row (kernels 0): each trial's metric averaged over the numbers of kernels both methods
  /// ran, then the paired test on those trial means; one test per claim, so no multiplicity
  /// across p.
  bool pool = false;
  /// B's column when it differs from A's (for example basis_ms against lspi_ms of one method);
  /// empty: the same metric.
  std::string metric_b;
};

struct KernelComparison {
  /// The number of kernels, or 0 for the pooled row (ComparisonOptions::pool).
  int kernels = 0;
  /// B's number of kernels: `kernels`, except when the selectors name two different p.
  int kernels_b = 0;
  Comparison comparison;
};

/// The metric's column (SummaryMetrics: mse, fraction_optimal, fraction_locally_optimal,
/// success_rate, test_score; or a time: total_ms, graph_ms, basis_ms, lspi_ms), A against B at each
/// number of kernels both have, ascending. A selector with a number of kernels restricts both
/// sides to it unless the other names its own; two different numbers (GGK:9@5 against OGK:5@20)
/// give one row that pairs the trials across them.
/// \throws InvalidArgument when a metric is unknown, a selector matches no row or several widths
///   (give one), the metric is empty for a selected row (not defined on the domain), or a number
///   of kernels has fewer than two trials on a side.
std::vector<KernelComparison> CompareMethods(const std::vector<TrialRecord>& records,
                                             const MethodSelector& a, const MethodSelector& b,
                                             std::string_view metric,
                                             const ComparisonOptions& options = {});

}  // namespace ggk
