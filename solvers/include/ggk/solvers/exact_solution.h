#pragma once
/// \file
/// The exact solution of an MDP (V*, Q*, pi*) and the operations that derive one from another.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ggk/core/mdp.h"
#include "ggk/core/types.h"
#include "ggk/solvers/greedy_policy.h"

namespace ggk {

/// V*, Q* and a greedy optimal policy.
struct ExactSolution {
  /// V*(s), length n; 0 in terminal states.
  Eigen::VectorXd v;
  /// Q*(s, a), n x m; -infinity for disallowed pairs (never NaN).
  Eigen::MatrixXd q;
  /// pi*(s): the lowest-index optimal action, kNoAction in terminal states.
  std::vector<ActionId> policy;
};

/// What an exact solver did.
struct ExactSolverSummary {
  /// Sweeps (value iteration) or policy improvements (policy iteration) performed.
  int iterations = 0;
  /// Value iteration: sup-norm change of the last sweep. Policy iteration: sup-norm Bellman
  /// residual of the final values.
  double residual = 0.0;
  /// Whether the stopping rule was met before the iteration cap.
  bool converged = false;
  /// Wall-clock time of the solve in milliseconds.
  double time_ms = 0.0;
  /// One line describing how the solver stopped.
  std::string message;
};

/// Q(s, a) = R(s, a) + gamma * sum_s' P(s'|s, a) V(s'); -infinity where a is disallowed.
/// Complexity O(nnz(P)). \throws InvalidArgument when v has the wrong size.
Eigen::MatrixXd ComputeQ(const Mdp& mdp, const Eigen::VectorXd& v);

/// Greedy policy over allowed actions: the lowest-index action whose Q is within tie_tolerance of
/// the best; kNoAction in terminal states.
std::vector<ActionId> GreedyPolicy(const Mdp& mdp, const Eigen::MatrixXd& q,
                                   double tie_tolerance = kDefaultTieTolerance);

/// Sup-norm Bellman optimality residual max_s |max_a Q_v(s, a) - v(s)| (terminal states: |v(s)|).
double BellmanResidual(const Mdp& mdp, const Eigen::VectorXd& v);

/// Fills q and policy of a solution whose v is set.
ExactSolution CompleteSolution(const Mdp& mdp, Eigen::VectorXd v);

}  // namespace ggk
