#include "ggk/validation/policy_metrics.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

double ValueEstimate(const Domain& domain, const Eigen::MatrixXd& q_hat, StateId s) {
  double v_hat = 0.0;
  bool any = false;
  for (ActionId a = 0; a < domain.num_actions(); ++a) {
    if (!domain.IsAllowed(s, a)) continue;
    v_hat = any ? std::max(v_hat, q_hat(s, a)) : q_hat(s, a);
    any = true;
  }
  return v_hat;
}

bool IsActionOptimal(const ExactSolution& exact, StateId s, ActionId a) {
  return a != kNoAction && exact.q(s, a) >= exact.v[s] - 1e-9 * std::max(1.0, std::abs(exact.v[s]));
}

std::vector<StateId> FollowPolicy(const Domain& domain, const std::vector<ActionId>& policy,
                                  StateId start, int max_steps) {
  if (start < 0 || start >= domain.num_states()) {
    throw InvalidArgument(
        fmt::format("FollowPolicy: start {} is out of range [0, {})", start, domain.num_states()));
  }
  Rng rng(0);  // the roll-outs run on the true dynamics; deterministic domains ignore rng
  std::vector<StateId> path = {start};
  StateId x = start;
  for (int step = 0; step < max_steps && !domain.IsGoal(x) && policy[x] != kNoAction; ++step) {
    x = domain.Step(x, policy[x], rng).next;
    path.push_back(x);
  }
  return path;
}

double SuccessRate(const Domain& domain, const std::vector<ActionId>& policy,
                   const TestProtocol& protocol) {
  if (protocol.starts.empty()) return std::numeric_limits<double>::quiet_NaN();
  int successes = 0;
  for (StateId start : protocol.starts) {
    if (domain.IsGoal(FollowPolicy(domain, policy, start, protocol.step_cap).back())) ++successes;
  }
  return static_cast<double>(successes) / static_cast<double>(protocol.starts.size());
}

PolicyMetrics EvaluatePolicy(const Domain& domain, const ExactSolution& exact,
                             const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy) {
  const int n = domain.num_states();
  const int m = domain.num_actions();
  if (q_hat.rows() != n || q_hat.cols() != m || static_cast<int>(policy.size()) != n ||
      exact.v.size() != n) {
    throw InvalidArgument(fmt::format(
        "EvaluatePolicy: sizes disagree (domain {} x {}, Q-hat {} x {}, policy {}, V* {})", n, m,
        q_hat.rows(), q_hat.cols(), policy.size(), exact.v.size()));
  }
  const auto distance = domain.DistanceToGoal();
  // Roll-outs follow the noise-free moves (a noisy maze's), or none (the chain walk).
  const Domain* rollout = domain.noise_free();
  const bool all_states = domain.goal_convention() == GoalConvention::kContinuing;
  PolicyMetrics metrics;
  double squared = 0.0;
  int mse_states = 0;
  int optimal = 0;
  int locally = 0;
  int reachable = 0;
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < m; ++a) {
      if (domain.IsAllowed(s, a) && std::isnan(q_hat(s, a))) {
        throw NumericalError(fmt::format("EvaluatePolicy: Q-hat({}, {}) is NaN", s, a));
      }
    }
    const double v_hat = ValueEstimate(domain, q_hat, s);
    const bool goal = domain.IsGoal(s);
    if (all_states || !goal) {
      squared += (v_hat - exact.v[s]) * (v_hat - exact.v[s]);
      ++mse_states;
    }
    if (goal) continue;
    ++metrics.num_states;
    if (IsActionOptimal(exact, s, policy[s])) {
      ++locally;
    } else {
      metrics.not_locally_optimal.push_back(s);
    }
    if (distance[s] < 1) {
      metrics.not_optimal.push_back(s);
      continue;
    }
    ++reachable;
    if (rollout == nullptr) continue;
    const std::vector<StateId> path = FollowPolicy(*rollout, policy, s, distance[s]);
    const int steps = static_cast<int>(path.size()) - 1;
    if (steps == distance[s] && domain.IsGoal(path.back())) {
      ++optimal;
    } else {
      metrics.not_optimal.push_back(s);
    }
  }
  if (const TestProtocol* test = domain.test_protocol(); test != nullptr && rollout != nullptr) {
    metrics.success_rate = SuccessRate(*rollout, policy, *test);
    metrics.test_starts = static_cast<int>(test->starts.size());
  }
  metrics.mse = mse_states > 0 ? squared / mse_states : 0.0;
  metrics.fraction_optimal =
      metrics.num_states > 0 ? static_cast<double>(optimal) / metrics.num_states : 0.0;
  metrics.fraction_optimal_ceiling =
      metrics.num_states > 0 ? static_cast<double>(reachable) / metrics.num_states : 1.0;
  if (rollout == nullptr) {
    // One roll-out of a random domain says nothing about reaching a goal in d(s) steps.
    metrics.fraction_optimal = metrics.fraction_optimal_ceiling =
        std::numeric_limits<double>::quiet_NaN();
    metrics.not_optimal.clear();
  }
  metrics.fraction_locally_optimal =
      metrics.num_states > 0 ? static_cast<double>(locally) / metrics.num_states : 0.0;
  return metrics;
}

}  // namespace ggk
