#pragma once
/// \file
/// Repeated transitions of a sample set merged into one row each: the one merge that LSPI and the
/// width tuner assemble LSTD-Q from.

#include <cstdint>
#include <span>
#include <vector>

#include "ggk/core/sample_set.h"
#include "ggk/core/types.h"

namespace ggk {

/// The distinct (group, s, a, s', absorbing) of a sample set, in order of first appearance, with
/// how many samples each stands for and the sum (and sum of squares) of their rewards. LSTD-Q's A
/// and b are the same sums over these rows as over the samples, with far fewer rows (a
/// deterministic maze has a few hundred distinct transitions among thousands of samples).
struct MergedTransitions {
  std::vector<StateId> s;
  std::vector<ActionId> a;
  std::vector<StateId> s_next;
  std::vector<bool> absorbing;
  /// The group of each row (0 without groups).
  std::vector<int> group;
  std::vector<double> count;
  std::vector<double> reward_sum;
  std::vector<double> reward_square_sum;

  std::size_t size() const { return s.size(); }

  /// Merges `samples`. `group` (one per sample, or empty for none) keeps samples of different
  /// groups, such as cross-validation folds, in different rows. Complexity O(t log t).
  static MergedTransitions Of(const SampleSet& samples, std::span<const int> group = {});
};

}  // namespace ggk
