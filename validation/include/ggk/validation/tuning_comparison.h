#pragma once
/// \file
/// Tuned widths against the grid chosen in hindsight: for each tuned method and p, the best grid
/// width of the untuned method with the same basis, extension and centers, the share of its
/// fraction of optimal states that tuning reaches, the paired difference over the trials (which
/// share samples) and the tuning cost in LSPI runs. The runner writes it to tuning.csv; ggk
/// experiment prints it; scripts/verdicts turns it into docs/tuning.md's target table.

#include <string>
#include <vector>

#include "ggk/validation/experiment_config.h"
#include "ggk/validation/experiment_summary.h"
#include "ggk/validation/statistics.h"
#include "ggk/validation/trial_table.h"

namespace ggk {

struct TuningComparison {
  std::string goal;
  /// The tuned method and the untuned method whose grid it is judged against.
  std::string method;
  std::string grid_method;
  int kernels = 0;
  /// The grid width with the highest mean fraction of optimal states at this p (hindsight).
  double best_sigma = 0.0;
  MetricSummary best;
  /// The mean tuned width and the tuned method's fraction of optimal states.
  double tuned_sigma = 0.0;
  MetricSummary tuned;
  /// tuned.mean / best.mean (0 when best.mean is 0).
  double share = 0.0;
  /// Paired tuned - best over the trials both ran (95%).
  Comparison difference;
  /// Mean tuning time over the mean time of the tuned method's final LSPI run.
  double tune_in_lspi_runs = 0.0;
};

/// One comparison per tuned method (that has a matching grid method) and p, in the order of the
/// summary rows. \throws InvalidArgument when the trial records cannot be paired (fewer than two
/// shared trials).
std::vector<TuningComparison> CompareTunedWithGrid(const ExperimentConfig& config,
                                                   const std::vector<SummaryRow>& rows,
                                                   const std::vector<TrialRecord>& records);

/// tuning.csv's text: goal,method,grid_method,kernels,best_sigma,best_optimal_mean,
/// best_optimal_se,tuned_sigma,tuned_optimal_mean,tuned_optimal_se,share,difference,
/// difference_low,difference_high,trials,tune_in_lspi_runs.
std::string TuningComparisonCsv(const std::vector<TuningComparison>& comparisons);

}  // namespace ggk
