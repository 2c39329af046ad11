#include "ggk/validation/tuning_comparison.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/validation/method_comparison.h"

namespace ggk {

std::vector<TuningComparison> CompareTunedWithGrid(const ExperimentConfig& config,
                                                   const std::vector<SummaryRow>& rows,
                                                   const std::vector<TrialRecord>& records) {
  const auto grid_of = [&](const MethodSpec& tuned) -> const MethodSweep* {
    for (const MethodSweep& m : config.methods) {
      if (!m.method.tune && m.method.basis.type == tuned.basis.type &&
          m.method.extension == tuned.extension &&
          m.method.basis.centers.strategy == tuned.basis.centers.strategy) {
        return &m;
      }
    }
    return nullptr;
  };
  std::vector<TuningComparison> out;
  for (const MethodSweep& sweep : config.methods) {
    if (!sweep.method.tune) continue;
    const MethodSweep* grid = grid_of(sweep.method);
    if (grid == nullptr) continue;
    for (const SummaryRow& t : rows) {
      if (t.method != sweep.method.name) continue;
      const SummaryRow* best = nullptr;
      for (const SummaryRow& g : rows) {
        if (g.method == grid->method.name && g.goal == t.goal && g.kernels == t.kernels &&
            (best == nullptr || g.fraction_optimal.mean > best->fraction_optimal.mean)) {
          best = &g;
        }
      }
      if (best == nullptr) continue;
      TuningComparison c;
      c.goal = t.goal;
      c.method = t.method;
      c.grid_method = grid->method.name;
      c.kernels = t.kernels;
      c.best_sigma = best->sigma;
      c.best = best->fraction_optimal;
      c.tuned_sigma = t.tuned_sigma_mean;
      c.tuned = t.fraction_optimal;
      c.share = best->fraction_optimal.mean > 0
                    ? t.fraction_optimal.mean / best->fraction_optimal.mean
                    : 0.0;
      MethodSelector a{t.method, std::nullopt, t.kernels, t.goal, std::nullopt};
      MethodSelector b{grid->method.name, best->sigma, t.kernels, t.goal, std::nullopt};
      if (t.trials >= 2) {
        c.difference = CompareMethods(records, a, b, "fraction_optimal").front().comparison;
      } else {  // one trial has no interval: the fields stay NaN (empty in tuning.csv)
        c.difference.n_a = c.difference.n_b = t.trials;
        c.difference.difference = c.difference.low = c.difference.high = NAN;
      }
      c.tune_in_lspi_runs = t.lspi_ms_mean > 0 ? t.tune_ms_mean / t.lspi_ms_mean : 0.0;
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::string TuningComparisonCsv(const std::vector<TuningComparison>& comparisons) {
  std::string out =
      "goal,method,grid_method,kernels,best_sigma,best_optimal_mean,best_optimal_se,tuned_sigma,"
      "tuned_optimal_mean,tuned_optimal_se,share,difference,difference_low,difference_high,"
      "trials,tune_in_lspi_runs\n";
  // NaN (a standard error or an interval of one trial) is an empty field.
  const auto number = [](double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); };
  for (const TuningComparison& c : comparisons) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.goal, c.method,
                       c.grid_method, c.kernels, c.best_sigma, number(c.best.mean),
                       number(c.best.se), c.tuned_sigma, number(c.tuned.mean), number(c.tuned.se),
                       c.share, number(c.difference.difference), number(c.difference.low),
                       number(c.difference.high), c.difference.n_a, c.tune_in_lspi_runs);
  }
  return out;
}

}  // namespace ggk
