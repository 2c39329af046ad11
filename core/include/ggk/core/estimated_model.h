#pragma once
/// \file
/// The transition model estimated from samples by counting (docs/notation.md, "Samples").

#include <cstdint>
#include <span>
#include <vector>

#include "ggk/core/sample_set.h"
#include "ggk/core/types.h"

namespace ggk {

/// P-hat(s' | s, a) = count(s, a, s') / count(s, a) and R-hat(s, a) = mean reward of (s, a), for
/// every sampled pair. Absorbing samples count like any other (their s' is the goal entered).
/// Immutable; safe to share between threads.
class EstimatedModel {
 public:
  /// One successor of a sampled pair.
  struct Successor {
    StateId next;
    double probability;
  };

  /// Counts `samples` of a domain with num_states states and num_actions actions.
  /// \throws InvalidArgument when a sample's state or action is out of range.
  EstimatedModel(const SampleSet& samples, int num_states, int num_actions);

  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }
  /// Number of samples of (s, a).
  std::uint32_t count(StateId s, ActionId a) const { return count_[Pair(s, a)]; }
  bool is_sampled(StateId s, ActionId a) const { return count(s, a) > 0; }
  /// Successors of (s, a) with their estimated probabilities (ascending by state; empty when
  /// the pair was never sampled).
  std::span<const Successor> successors(StateId s, ActionId a) const {
    const std::size_t i = Pair(s, a);
    return {successors_.data() + offsets_[i], successors_.data() + offsets_[i + 1]};
  }
  /// R-hat(s, a); 0 for an unsampled pair.
  double reward(StateId s, ActionId a) const { return reward_[Pair(s, a)]; }
  /// Number of distinct sampled (s, a) pairs.
  std::size_t num_sampled_pairs() const;

 private:
  std::size_t Pair(StateId s, ActionId a) const {
    return static_cast<std::size_t>(s) * num_actions_ + a;
  }

  int num_states_;
  int num_actions_;
  std::vector<std::uint32_t> count_;
  std::vector<double> reward_;
  std::vector<std::uint32_t> offsets_;
  std::vector<Successor> successors_;
};

}  // namespace ggk
