#pragma once
/// \file
/// A bracketing search over log sigma for objectives that are not smooth in the width, such as
/// the value of the greedy policy a width produces (docs/tuning.md).

#include <functional>
#include <utility>
#include <vector>

namespace ggk {

struct WidthSearchOptions {
  /// Bounds on sigma, 0 < min_sigma < max_sigma.
  double min_sigma = 0.5;
  double max_sigma = 30.0;
  /// Log-spaced widths evaluated first, >= 3.
  int grid = 7;
  /// Golden-section steps between the best grid width's neighbours, >= 0.
  int refine = 6;
  /// Scores within this relative distance of the best count as tied, >= 0.
  double tie_tolerance = 1e-9;
  void Validate() const;
};

struct WidthSearchResult {
  double sigma = 0.0;
  double score = 0.0;
  /// Every (sigma, score) evaluated, in order; its size is the number of evaluations.
  std::vector<std::pair<double, double>> tried;
};

/// Maximises `score(sigma)` over [min_sigma, max_sigma]: the log-spaced grid first; where the best
/// score is reached on a run of neighbouring grid widths (a plateau: the same greedy policy), the
/// width in the geometric middle of the run (one more evaluation when the run has an even
/// length); else golden-section steps on log sigma between the best grid width's neighbours. Ties
/// go to the width evaluated first. Deterministic; at most grid + refine + 1 evaluations.
/// \throws InvalidArgument for invalid options.
WidthSearchResult MaximizeOverLogWidth(const std::function<double(double)>& score,
                                       const WidthSearchOptions& options);

}  // namespace ggk
