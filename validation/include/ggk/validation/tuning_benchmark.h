#pragma once
/// \file
/// The width-selection benchmark over many layouts (docs/tuning.md, `ggk reproduce tuning`): each
/// layout's tuned-against-grid comparisons (tuning_comparison.h), and their distribution per
/// half (design, held out), tuned method and p.

#include <string>
#include <vector>

#include "ggk/validation/tuning_comparison.h"

namespace ggk {

/// One layout's comparison for one tuned method and p.
struct TuningBenchmarkRow {
  /// The layout's config name, e.g. tuning-heldout-07.
  std::string layout;
  /// "design" or "heldout" (from the name; "paper" for any other config).
  std::string split;
  TuningComparison comparison;
};

/// The share targets of the benchmark (issue 15, docs/tuning.md): a mean share of at least 95% of
/// the hindsight-best grid width, and no layout below 80%. (The cost target, at most 20 LSPI runs
/// per trial, is judged by scripts/tuning-table from mean_lspi_runs.)
inline constexpr double kTuningMeanShareTarget = 0.95;
inline constexpr double kTuningFloorShare = 0.8;

/// The distribution over layouts of one half, tuned method and p.
struct TuningBenchmarkSummary {
  std::string split;
  std::string method;
  int kernels = 0;
  int layouts = 0;
  /// Shares of the hindsight-best grid width's fraction of optimal states.
  double mean_share = 0.0;
  /// 95% Student t interval of the mean share, the layouts as the units (df = layouts - 1); NaN
  /// with fewer than two layouts.
  double share_low = 0.0;
  double share_high = 0.0;
  /// The mean-share target decided by that interval: "met" when share_low >= 95%, "missed" when
  /// share_high < 95%, "inconclusive" otherwise (and with fewer than two layouts).
  std::string mean_verdict;
  double median_share = 0.0;
  double min_share = 0.0;
  std::string worst_layout;
  /// Layouts below kTuningFloorShare of the best grid width.
  int below_80 = 0;
  /// Mean tuning cost in LSPI runs.
  double mean_lspi_runs = 0.0;
  /// Mean over layouts of the tuned and of the best grid width's fraction of optimal states:
  /// what compares center strategies, whose grids differ.
  double mean_tuned_optimal = 0.0;
  double mean_best_optimal = 0.0;
};

/// The half a config name belongs to: "design" (tuning-design-*), "heldout" (tuning-heldout-*),
/// else "paper".
std::string TuningSplit(const std::string& config_name);

/// One summary per (split, method, p), in order of first appearance.
std::vector<TuningBenchmarkSummary> SummarizeTuningBenchmark(
    const std::vector<TuningBenchmarkRow>& rows);

/// benchmark.csv: layout,split,method,kernels,best_sigma,best_optimal,tuned_sigma,tuned_optimal,
/// share,tune_in_lspi_runs.
std::string TuningBenchmarkCsv(const std::vector<TuningBenchmarkRow>& rows);
/// benchmark-summary.csv: split,method,kernels,layouts,mean_share,share_low,share_high,
/// mean_verdict,median_share,min_share,worst_layout,below_80,mean_lspi_runs,mean_tuned_optimal,
/// mean_best_optimal.
std::string TuningBenchmarkSummaryCsv(const std::vector<TuningBenchmarkSummary>& summary);

}  // namespace ggk
