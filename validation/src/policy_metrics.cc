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
  const bool all_states = domain.goal_convention() == GoalConvention::kContinuing;
  PolicyMetrics metrics;
  double squared = 0.0;
  int mse_states = 0;
  int optimal = 0;
  int locally = 0;
  Rng rng(0);  // the roll-outs run on the true dynamics; deterministic domains ignore rng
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
    if (IsActionOptimal(exact, s, policy[s])) ++locally;
    if (distance[s] < 1) continue;
    StateId x = s;
    int steps = 0;
    bool reached = false;
    while (steps < distance[s] && policy[x] != kNoAction) {
      const Transition t = domain.Step(x, policy[x], rng);
      ++steps;
      x = t.next;
      if (domain.IsGoal(x)) {
        reached = true;
        break;
      }
    }
    if (reached && steps == distance[s]) ++optimal;
  }
  metrics.mse = mse_states > 0 ? squared / mse_states : 0.0;
  metrics.fraction_optimal =
      metrics.num_states > 0 ? static_cast<double>(optimal) / metrics.num_states : 0.0;
  metrics.fraction_locally_optimal =
      metrics.num_states > 0 ? static_cast<double>(locally) / metrics.num_states : 0.0;
  return metrics;
}

}  // namespace ggk
