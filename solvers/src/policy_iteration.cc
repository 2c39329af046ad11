#include "ggk/solvers/policy_iteration.h"

#include <fmt/format.h>

#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <cmath>
#include <limits>

#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"

namespace ggk {

void PolicyIteration::Options::Validate() const {
  if (max_iterations < 1) {
    throw InvalidArgument(
        fmt::format("PolicyIteration: max_iterations = {} must be >= 1", max_iterations));
  }
  if (!(improvement_tolerance >= 0.0) || !std::isfinite(improvement_tolerance)) {
    throw InvalidArgument(
        fmt::format("PolicyIteration: improvement_tolerance = {} must be finite and >= 0",
                    improvement_tolerance));
  }
}

PolicyIteration::PolicyIteration(const Options& options) : options_(options) {
  options_.Validate();
}

ExactSolution PolicyIteration::Solve(const Mdp& mdp, ExactSolverSummary* summary) const {
  const Stopwatch started;
  const int n = mdp.num_states();
  const double gamma = mdp.gamma();

  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  std::vector<ActionId> policy = GreedyPolicy(mdp, ComputeQ(mdp, v), 0.0);
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  std::vector<Eigen::Triplet<double>> entries;
  int iterations = 0;
  bool stable = false;
  while (iterations < options_.max_iterations && !stable) {
    ++iterations;
    // Evaluate: (I - gamma P_pi) V = R_pi, with V = 0 rows for terminal states.
    entries.clear();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (StateId s = 0; s < n; ++s) {
      const ActionId a = policy[s];
      if (a == kNoAction) {
        entries.emplace_back(s, s, 1.0);
        continue;
      }
      rhs[s] = mdp.reward(s, a);
      double diagonal = 1.0;
      for (Mdp::TransitionMatrix::InnerIterator it(mdp.transitions(a), s); it; ++it) {
        if (it.col() == s) {
          diagonal -= gamma * it.value();
        } else {
          entries.emplace_back(s, static_cast<int>(it.col()), -gamma * it.value());
        }
      }
      entries.emplace_back(s, s, diagonal);
    }
    Eigen::SparseMatrix<double> system(n, n);
    system.setFromTriplets(entries.begin(), entries.end());
    lu.compute(system);
    if (lu.info() != Eigen::Success) {
      throw NumericalError(
          fmt::format("PolicyIteration: UMFPACK could not factorise I - gamma P_pi at iteration {}",
                      iterations));
    }
    v = lu.solve(rhs);
    for (StateId s = 0; s < n; ++s) {
      if (!std::isfinite(v[s])) {
        throw NumericalError(
            fmt::format("PolicyIteration: V({}) = {} after evaluation {}", s, v[s], iterations));
      }
    }
    // Improve: switch only on a strict gain, so tied actions never make the policy cycle.
    const Eigen::MatrixXd q = ComputeQ(mdp, v);
    stable = true;
    for (StateId s = 0; s < n; ++s) {
      if (policy[s] == kNoAction) continue;
      ActionId best = policy[s];
      for (ActionId a = 0; a < mdp.num_actions(); ++a) {
        if (mdp.is_allowed(s, a) && q(s, a) > q(s, best) + options_.improvement_tolerance) best = a;
      }
      if (best != policy[s]) {
        policy[s] = best;
        stable = false;
      }
    }
  }
  ExactSolution solution = CompleteSolution(mdp, std::move(v));
  if (summary != nullptr) {
    summary->iterations = iterations;
    summary->residual = BellmanResidual(mdp, solution.v);
    summary->converged = stable;
    summary->time_ms = started.ElapsedMs();
    summary->message =
        stable ? fmt::format(
                     "policy iteration converged: policy stable after {} evaluations, "
                     "Bellman residual {:.3g}",
                     iterations, summary->residual)
               : fmt::format("policy iteration stopped at the cap of {} iterations", iterations);
  }
  return solution;
}

}  // namespace ggk
