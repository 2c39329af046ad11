#pragma once
/// \file
/// The paper's sampling protocol: N series of random walks of L steps.

#include "ggk/core/continuous_domain.h"
#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"
#include "ggk/core/number_rule.h"
#include "ggk/core/random.h"
#include "ggk/core/sample_set.h"

namespace ggk {

/// Random-walk sampler (paper sections 4-5: 20 x 500 and 20 x 300).
///
/// Each of num_walks series makes exactly walk_length transitions. A series starts at a state drawn
/// uniformly from the start candidates: the non-goal states with at least one allowed action. Each
/// step takes an allowed action drawn uniformly. After an absorbing step, or on reaching a state
/// without allowed actions, the walk restarts at a fresh uniform start candidate; restarts count
/// toward nothing (the series still makes walk_length transitions).
class RandomWalkSampler {
 public:
  /// The rules of N and L, read by Options::Validate, the config and the flags (--walks,
  /// --length); the memory budget bounds their product (Memory()).
  static constexpr NumberRule kWalksRule{1, 1e6, false, false, true};
  static constexpr NumberRule kLengthRule{1, 1e8, false, false, true};

  struct Options {
    /// Number of series N (kWalksRule).
    int num_walks = 20;
    /// Transitions per series L (kLengthRule).
    int walk_length = 300;
    /// Throws InvalidArgument naming the field, value and rule.
    void Validate() const;
  };

  explicit RandomWalkSampler(const Options& options);

  /// What Sample() allocates: num_walks x walk_length samples of a finite domain (`dimension` 0)
  /// or of a continuous domain with states of `dimension` coordinates.
  MemoryEstimate Memory(int dimension = 0) const;

  /// Draws num_walks * walk_length samples using only rng (deterministic for a given rng state).
  /// Memory() is checked against the budget first.
  /// \throws InvalidArgument when the domain has no start candidate; ResourceExhausted above the
  /// memory budget.
  SampleSet Sample(const Domain& domain, Rng& rng) const;
  /// The same protocol on a continuous domain: each series starts at ContinuousDomain::Reset,
  /// takes uniformly drawn allowed actions and restarts after a terminal step.
  /// \throws InvalidArgument when a state allows no action; ResourceExhausted above the budget.
  ContinuousSampleSet Sample(const ContinuousDomain& domain, Rng& rng) const;

 private:
  Options options_;
};

}  // namespace ggk
