#include "ggk/solvers/estimated_policy_value.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ggk/core/error.h"

namespace ggk {

EstimatedPolicyValue EstimatedPolicyValue::Of(const MergedTransitions& merged, int num_states,
                                              std::span<const ActionId> policy, double gamma,
                                              double tolerance, int max_sweeps) {
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    throw InvalidArgument(fmt::format("EstimatedPolicyValue: gamma = {} is outside [0, 1)", gamma));
  }
  if (static_cast<int>(policy.size()) != num_states) {
    throw InvalidArgument(
        fmt::format("EstimatedPolicyValue: the policy has {} actions for {} states", policy.size(),
                    num_states));
  }
  // The rows of each state's chosen pair, in CSR form.
  const std::size_t n = static_cast<std::size_t>(num_states);
  std::vector<std::uint32_t> offsets(n + 1, 0);
  std::vector<char> sampled_state(n, 0);
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const StateId s = merged.s[i];
    if (s < 0 || s >= num_states || merged.s_next[i] < 0 || merged.s_next[i] >= num_states) {
      throw InvalidArgument(
          fmt::format("EstimatedPolicyValue: transition {} -> {} is outside the {} states", s,
                      merged.s_next[i], num_states));
    }
    sampled_state[static_cast<std::size_t>(s)] = 1;
    if (merged.a[i] == policy[static_cast<std::size_t>(s)])
      ++offsets[static_cast<std::size_t>(s) + 1];
  }
  for (std::size_t s = 0; s < n; ++s) offsets[s + 1] += offsets[s];
  std::vector<std::uint32_t> rows(offsets[n]);
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const auto s = static_cast<std::size_t>(merged.s[i]);
    if (merged.a[i] == policy[s]) rows[fill[s]++] = static_cast<std::uint32_t>(i);
  }
  // Per state: the mean reward and the weights of the successors' values.
  std::vector<double> reward(n, 0.0);
  std::vector<double> total(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    for (std::uint32_t k = offsets[s]; k < offsets[s + 1]; ++k) {
      total[s] += merged.count[rows[k]];
      reward[s] += merged.reward_sum[rows[k]];
    }
    if (total[s] > 0.0) reward[s] /= total[s];
  }
  EstimatedPolicyValue out;
  out.values = Eigen::VectorXd::Zero(num_states);
  for (out.sweeps = 0; out.sweeps < max_sweeps;) {
    ++out.sweeps;
    double moved = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
      if (total[s] == 0.0) continue;
      double future = 0.0;
      for (std::uint32_t k = offsets[s]; k < offsets[s + 1]; ++k) {
        const std::uint32_t i = rows[k];
        if (!merged.absorbing[i]) future += merged.count[i] * out.values[merged.s_next[i]];
      }
      const double v = reward[s] + gamma * future / total[s];
      moved = std::max(moved, std::abs(v - out.values[static_cast<Eigen::Index>(s)]));
      out.values[static_cast<Eigen::Index>(s)] = v;
    }
    if (moved <= tolerance) break;
  }
  double sum = 0.0;
  int states = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (!sampled_state[s]) continue;
    ++states;
    sum += out.values[static_cast<Eigen::Index>(s)];
    if (total[s] == 0.0) ++out.unsampled_choices;
  }
  out.mean = states > 0 ? sum / states : 0.0;
  return out;
}

}  // namespace ggk
