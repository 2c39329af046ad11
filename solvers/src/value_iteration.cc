#include "ggk/solvers/value_iteration.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"

namespace ggk {
namespace {

// Breadth-first order over the reversed transition graph from the reward sources (states with a
// rewarded allowed action) and the terminal states; unreached states follow in natural order.
std::vector<StateId> RewardOrder(const Mdp& mdp) {
  const int n = mdp.num_states();
  const int m = mdp.num_actions();
  std::vector<std::int64_t> start(n + 1, 0);
  for (ActionId a = 0; a < m; ++a) {
    const auto& p = mdp.transitions(a);
    for (int k = 0; k < p.nonZeros(); ++k) ++start[p.innerIndexPtr()[k] + 1];
  }
  for (int s = 0; s < n; ++s) start[s + 1] += start[s];
  std::vector<StateId> predecessors(static_cast<std::size_t>(start[n]));
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (ActionId a = 0; a < m; ++a) {
    const auto& p = mdp.transitions(a);
    for (StateId s = 0; s < n; ++s) {
      for (int k = p.outerIndexPtr()[s]; k < p.outerIndexPtr()[s + 1]; ++k) {
        if (p.valuePtr()[k] > 0.0) predecessors[fill[p.innerIndexPtr()[k]]++] = s;
      }
    }
  }
  std::vector<StateId> order;
  order.reserve(n);
  std::vector<std::uint8_t> seen(n, 0);
  for (StateId s = 0; s < n; ++s) {
    bool source = mdp.is_terminal(s);
    for (ActionId a = 0; a < m && !source; ++a) {
      source = mdp.is_allowed(s, a) && mdp.reward(s, a) != 0.0;
    }
    if (source) {
      seen[s] = 1;
      order.push_back(s);
    }
  }
  for (std::size_t head = 0; head < order.size(); ++head) {
    const StateId u = order[head];
    for (std::int64_t k = start[u]; k < start[u + 1]; ++k) {
      const StateId w = predecessors[k];
      if (!seen[w]) {
        seen[w] = 1;
        order.push_back(w);
      }
    }
  }
  for (StateId s = 0; s < n; ++s) {
    if (!seen[s]) order.push_back(s);
  }
  return order;
}

}  // namespace

std::string ToString(ValueIterationSweep sweep) {
  return EnumToString(kValueIterationSweepNames, sweep);
}

ValueIterationSweep ValueIterationSweepFromString(std::string_view text) {
  return EnumFromString(kValueIterationSweepNames, text, "sweep");
}

void ValueIteration::Options::Validate() const {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    throw InvalidArgument(fmt::format(
        "ValueIteration: tolerance = {} must be finite and > 0 (for example 1e-12)", tolerance));
  }
  if (max_iterations < 1) {
    throw InvalidArgument(
        fmt::format("ValueIteration: max_iterations = {} must be >= 1", max_iterations));
  }
}

ValueIteration::ValueIteration(const Options& options) : options_(options) { options_.Validate(); }

ExactSolution ValueIteration::Solve(const Mdp& mdp, ExactSolverSummary* summary) const {
  const Stopwatch started;
  const int n = mdp.num_states();
  const int m = mdp.num_actions();
  const double gamma = mdp.gamma();
  const bool jacobi = options_.sweep == ValueIterationSweep::kJacobi;
  // The stopping rule bounds ||V - V*||_inf by tolerance gamma / (1 - gamma). A tolerance near the
  // rewards' scale stops after one sweep with values of no use (1e300 gave V* = 0 where it is
  // 0.254), so that bound must stay within kMaxValueError of the values' scale max|r| / (1 -
  // gamma). Rewards that are all 0 have no scale to lose.
  double scale = 0.0;
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < m; ++a) {
      if (mdp.is_allowed(s, a)) scale = std::max(scale, std::abs(mdp.reward(s, a)));
    }
  }
  // Without a reward V* = 0, which the first sweep reaches exactly whatever the tolerance.
  if (scale > 0.0 && options_.tolerance * gamma > kMaxValueError * scale) {
    throw InvalidArgument(fmt::format(
        "value iteration: tolerance {:g} is too coarse for rewards up to {:g} at gamma {:g}: the "
        "values could be off by {:.3g} (tolerance x gamma / (1 - gamma)), more than {:g} of their "
        "scale {:.3g}; use a tolerance of at most {:.3g}",
        options_.tolerance, scale, gamma, options_.tolerance * gamma / (1 - gamma), kMaxValueError,
        scale / (1 - gamma), kMaxValueError * scale / gamma));
  }

  std::vector<StateId> order;
  if (options_.sweep == ValueIterationSweep::kGaussSeidelRewardOrder) {
    order = RewardOrder(mdp);
  } else {
    order.resize(n);
    for (StateId s = 0; s < n; ++s) order[s] = s;
  }
  // Raw CSR views: the inner loop touches only contiguous arrays.
  std::vector<const int*> row_start(m);
  std::vector<const int*> column(m);
  std::vector<const double*> probability(m);
  for (ActionId a = 0; a < m; ++a) {
    row_start[a] = mdp.transitions(a).outerIndexPtr();
    column[a] = mdp.transitions(a).innerIndexPtr();
    probability[a] = mdp.transitions(a).valuePtr();
  }
  const double* reward = mdp.rewards().data();

  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd previous;
  int iterations = 0;
  double delta = std::numeric_limits<double>::infinity();
  while (iterations < options_.max_iterations) {
    ++iterations;
    if (jacobi) previous = v;
    const double* source = jacobi ? previous.data() : v.data();
    delta = 0.0;
    for (const StateId s : order) {
      if (mdp.is_terminal(s)) continue;
      double best = -std::numeric_limits<double>::infinity();
      for (ActionId a = 0; a < m; ++a) {
        if (!mdp.is_allowed(s, a)) continue;
        double expected = 0.0;
        for (int k = row_start[a][s]; k < row_start[a][s + 1]; ++k) {
          expected += probability[a][k] * source[column[a][k]];
        }
        best = std::max(best, reward[static_cast<std::size_t>(a) * n + s] + gamma * expected);
      }
      delta = std::max(delta, std::abs(best - v[s]));
      v[s] = best;
    }
    if (!std::isfinite(delta)) {
      for (StateId s = 0; s < n; ++s) {
        if (!std::isfinite(v[s])) {
          throw NumericalError(
              fmt::format("ValueIteration: V({}) = {} at sweep {}", s, v[s], iterations));
        }
      }
    }
    if (delta < options_.tolerance) break;
  }
  ExactSolution solution = CompleteSolution(mdp, std::move(v));
  if (summary != nullptr) {
    summary->iterations = iterations;
    summary->residual = delta;
    summary->converged = delta < options_.tolerance;
    summary->time_ms = started.ElapsedMs();
    summary->message =
        summary->converged
            ? fmt::format(
                  "value iteration ({}) converged: sweep change {:.3g} < tolerance {:.3g} "
                  "after {} sweeps",
                  ToString(options_.sweep), delta, options_.tolerance, iterations)
            : fmt::format("value iteration ({}) stopped at the cap of {} sweeps with change {:.3g}",
                          ToString(options_.sweep), iterations, delta);
  }
  return solution;
}

}  // namespace ggk
