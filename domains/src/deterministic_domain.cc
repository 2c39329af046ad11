#include "ggk/domains/deterministic_domain.h"

#include <fmt/format.h>

#include <deque>

#include "ggk/core/error.h"

namespace ggk {

MemoryEstimate DeterministicDomain::Memory(double num_states, int num_actions) {
  return MemoryEstimate()
      .Add("state-action tables and the true model", num_states * num_actions, 40)
      .Add("per-state tables and the exact solution", num_states, 64);
}

void DeterministicDomain::Finish(GoalConvention convention, std::vector<std::string> action_names,
                                 std::vector<StateId> successor,
                                 std::vector<std::uint8_t> is_goal) {
  convention_ = convention;
  action_names_ = std::move(action_names);
  successor_ = std::move(successor);
  is_goal_ = std::move(is_goal);
  const int n = num_states();
  goals_.clear();
  for (StateId s = 0; s < n; ++s) {
    if (is_goal_[s]) goals_.push_back(s);
  }
  // Reversed moves in compressed form: predecessors of v are first[v] .. first[v + 1].
  std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < num_actions(); ++a) {
      const StateId v = Successor(s, a);
      if (v >= 0) ++first[v + 1];
    }
  }
  for (int v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<StateId> predecessor(static_cast<std::size_t>(first[n]));
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < num_actions(); ++a) {
      const StateId v = Successor(s, a);
      if (v >= 0) predecessor[fill[v]++] = s;
    }
  }
  // BFS from all goals over reversed moves. A goal has distance 0 and is never expanded past as
  // an intermediate state, which is what the absorbing convention requires; under the continuing
  // convention the nearest goal is still the first one met, so the distances agree.
  distance_to_goal_.assign(n, -1);
  std::deque<StateId> queue;
  for (StateId g : goals_) {
    distance_to_goal_[g] = 0;
    queue.push_back(g);
  }
  while (!queue.empty()) {
    const StateId v = queue.front();
    queue.pop_front();
    for (int i = first[v]; i < first[v + 1]; ++i) {
      const StateId u = predecessor[i];
      if (distance_to_goal_[u] < 0) {
        distance_to_goal_[u] = distance_to_goal_[v] + 1;
        queue.push_back(u);
      }
    }
  }
}

std::string DeterministicDomain::ActionName(ActionId a) const {
  if (a < 0 || a >= num_actions()) {
    throw InvalidArgument(
        fmt::format("{}: action {} is out of range [0, {})", name(), a, num_actions()));
  }
  return action_names_[a];
}

bool DeterministicDomain::IsAllowed(StateId s, ActionId a) const {
  if (convention_ == GoalConvention::kAbsorbing && is_goal_[s]) return false;
  return Successor(s, a) >= 0;
}

Transition DeterministicDomain::Step(StateId s, ActionId a, Rng& /*rng*/) const {
  if (s < 0 || s >= num_states() || a < 0 || a >= num_actions() || !IsAllowed(s, a)) {
    throw InvalidArgument(fmt::format("{}: action {} is not allowed in state {}", name(), a, s));
  }
  const StateId next = Successor(s, a);
  Transition t;
  t.next = next;
  t.reward = is_goal_[next] ? 1.0 : 0.0;
  t.absorbing = convention_ == GoalConvention::kAbsorbing && is_goal_[next];
  return t;
}

bool DeterministicDomain::CanProduce(StateId s, ActionId a, const Transition& t) const {
  Rng unused(0);
  const Transition step = Step(s, a, unused);
  return step.next == t.next && step.reward == t.reward && step.absorbing == t.absorbing;
}

Mdp DeterministicDomain::TrueMdp(double gamma) const {
  const int n = num_states();
  const int m = num_actions();
  std::vector<Mdp::TransitionMatrix> transitions;
  Eigen::MatrixXd reward = Eigen::MatrixXd::Zero(n, m);
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(n) * m, 0);
  for (ActionId a = 0; a < m; ++a) {
    Mdp::TransitionMatrix p(n, n);
    std::vector<Eigen::Triplet<double, std::int32_t>> entries;
    entries.reserve(n);
    for (StateId s = 0; s < n; ++s) {
      if (!IsAllowed(s, a)) continue;
      const StateId next = Successor(s, a);
      entries.emplace_back(s, next, 1.0);
      allowed[static_cast<std::size_t>(s) * m + a] = 1;
      reward(s, a) = is_goal_[next] ? 1.0 : 0.0;
    }
    p.setFromTriplets(entries.begin(), entries.end());
    transitions.push_back(std::move(p));
  }
  return Mdp(std::move(transitions), std::move(reward), std::move(allowed), gamma);
}

}  // namespace ggk
