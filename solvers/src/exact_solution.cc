#include "ggk/solvers/exact_solution.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "ggk/core/error.h"

namespace ggk {

Eigen::MatrixXd ComputeQ(const Mdp& mdp, const Eigen::VectorXd& v) {
  const int n = mdp.num_states();
  const int m = mdp.num_actions();
  if (v.size() != n) {
    throw InvalidArgument(
        fmt::format("ComputeQ: value vector has {} entries, the MDP has {} states", v.size(), n));
  }
  Eigen::MatrixXd q(n, m);
  for (ActionId a = 0; a < m; ++a) {
    const Eigen::VectorXd next = mdp.transitions(a) * v;
    for (StateId s = 0; s < n; ++s) {
      q(s, a) = mdp.is_allowed(s, a) ? mdp.reward(s, a) + mdp.gamma() * next[s]
                                     : -std::numeric_limits<double>::infinity();
    }
  }
  return q;
}

std::vector<ActionId> GreedyPolicy(const Mdp& mdp, const Eigen::MatrixXd& q, double tie_tolerance) {
  const int n = mdp.num_states();
  const int m = mdp.num_actions();
  GGK_CHECK(q.rows() == n && q.cols() == m);
  std::vector<ActionId> policy(n, kNoAction);
  for (StateId s = 0; s < n; ++s) {
    policy[s] = GreedyAction(
        m, [&](ActionId a) { return mdp.is_allowed(s, a); }, [&](ActionId a) { return q(s, a); },
        tie_tolerance);
  }
  return policy;
}

double BellmanResidual(const Mdp& mdp, const Eigen::VectorXd& v) {
  const Eigen::MatrixXd q = ComputeQ(mdp, v);
  double residual = 0.0;
  for (StateId s = 0; s < mdp.num_states(); ++s) {
    const double backed_up = mdp.is_terminal(s) ? 0.0 : q.row(s).maxCoeff();
    residual = std::max(residual, std::abs(backed_up - v[s]));
  }
  return residual;
}

ExactSolution CompleteSolution(const Mdp& mdp, Eigen::VectorXd v) {
  ExactSolution solution;
  solution.q = ComputeQ(mdp, v);
  solution.policy = GreedyPolicy(mdp, solution.q);
  solution.v = std::move(v);
  return solution;
}

}  // namespace ggk
