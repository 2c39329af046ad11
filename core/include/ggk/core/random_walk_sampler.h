#pragma once
/// \file
/// The paper's sampling protocol: N series of random walks of L steps.

#include "ggk/core/continuous_domain.h"
#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/domain.h"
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
  struct Options {
    /// Number of series N, >= 1.
    int num_walks = 20;
    /// Transitions per series L, >= 1.
    int walk_length = 300;
    /// Throws InvalidArgument naming the field, value and rule.
    void Validate() const;
  };

  explicit RandomWalkSampler(const Options& options);

  /// Draws num_walks * walk_length samples using only rng (deterministic for a given rng state).
  /// \throws InvalidArgument when the domain has no start candidate.
  SampleSet Sample(const Domain& domain, Rng& rng) const;
  /// The same protocol on a continuous domain: each series starts at ContinuousDomain::Reset,
  /// takes uniformly drawn allowed actions and restarts after a terminal step.
  /// \throws InvalidArgument when a state allows no action.
  ContinuousSampleSet Sample(const ContinuousDomain& domain, Rng& rng) const;

 private:
  Options options_;
};

}  // namespace ggk
