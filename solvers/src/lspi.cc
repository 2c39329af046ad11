#include "ggk/solvers/lspi.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "ggk/core/error.h"
#include "ggk/core/merged_transitions.h"
#include "ggk/core/stopwatch.h"
#include "ggk/solvers/greedy_policy.h"
#include "lspi_iterations.h"

namespace ggk {
namespace {

std::vector<ActionId> Greedy(const Eigen::MatrixXd& q, const std::vector<std::uint8_t>& allowed,
                             int m, double tie_tolerance) {
  const auto n = static_cast<int>(q.rows());
  std::vector<ActionId> policy(n, kNoAction);
  for (int s = 0; s < n; ++s) {
    policy[s] = GreedyAction(
        m, [&](ActionId a) { return allowed[static_cast<std::size_t>(s) * m + a] != 0; },
        [&](ActionId a) { return q(s, a); }, tie_tolerance);
  }
  return policy;
}

}  // namespace

std::string ToString(Lspi::Termination termination) {
  switch (termination) {
    case Lspi::Termination::kConverged:
      return "converged";
    case Lspi::Termination::kPolicyCycle:
      return "policy-cycle";
    case Lspi::Termination::kMaxIterations:
      return "max-iterations";
  }
  return "unknown";
}

void Lspi::Options::Validate() const {
  kMaxIterationsRule.Check(max_iterations, "Lspi: max_iterations");
  if (!(weight_tolerance > 0.0)) {
    throw InvalidArgument(fmt::format("Lspi: weight_tolerance = {} must be > 0", weight_tolerance));
  }
  if (!(tie_tolerance >= 0.0))
    throw InvalidArgument(fmt::format("Lspi: tie_tolerance = {} must be >= 0", tie_tolerance));
  lstd.Validate();
}

Lspi::Lspi(const Options& options) : options_(options) { options_.Validate(); }

Eigen::MatrixXd Lspi::QValues(const StateActionBasis& basis, const Eigen::VectorXd& weights,
                              const Domain& domain) {
  const int n = domain.num_states();
  const int m = basis.num_actions();
  const int p = basis.num_state_features();
  Eigen::MatrixXd q(n, m);
  Eigen::VectorXd block_weights(p);
  for (ActionId a = 0; a < m; ++a) {
    for (int j = 0; j < p; ++j) block_weights[j] = weights[basis.FeatureIndex(a, j)];
    for (StateId s = 0; s < n; ++s) {
      q(s, a) = domain.IsAllowed(s, a) ? basis.BlockDot(s, a, block_weights)
                                       : -std::numeric_limits<double>::infinity();
    }
  }
  return q;
}

Lspi::Result Lspi::Run(const StateActionBasis& basis, const SampleSet& samples,
                       const Domain& domain, double gamma, Summary* summary) const {
  const int n = domain.num_states();
  const int m = domain.num_actions();
  if (basis.num_actions() != m || basis.state_basis().num_states() != n) {
    throw InvalidArgument(
        fmt::format("Lspi: the basis covers {} states x {} actions, the domain {} x {}",
                    basis.state_basis().num_states(), basis.num_actions(), n, m));
  }
  if (samples.empty()) throw InvalidArgument("Lspi: the sample set is empty");
  samples.Validate(domain);
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(n) * m);
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < m; ++a)
      allowed[static_cast<std::size_t>(s) * m + a] = domain.IsAllowed(s, a);
  }
  // Repeated transitions are merged into one row with a count and the sum of their rewards.
  const MergedTransitions rows = MergedTransitions::Of(samples);
  const std::vector<StateId>& states = rows.s;
  const std::vector<ActionId>& actions = rows.a;
  const std::vector<StateId>& next_states = rows.s_next;
  const std::vector<bool>& absorbing = rows.absorbing;
  const std::size_t t = rows.size();
  const Eigen::VectorXd rewards =
      Eigen::Map<const Eigen::VectorXd>(rows.reward_sum.data(), static_cast<Eigen::Index>(t));
  const Eigen::VectorXd counts =
      Eigen::Map<const Eigen::VectorXd>(rows.count.data(), static_cast<Eigen::Index>(t));
  // Phi(s_i, a_i) does not depend on the policy: built once.
  const BlockFeatures phi = basis.Assemble(states, actions);

  Result result;
  result.q = QValues(basis, Eigen::VectorXd::Zero(basis.num_features()), domain);
  result.policy = Greedy(result.q, allowed, m, options_.tie_tolerance);
  Summary local;
  std::vector<ActionId> next_actions(t);
  result.weights = internal::RunLspiIterations(
      options_, phi, rewards, &counts, gamma,
      [&](const Eigen::VectorXd& w) {
        result.q = QValues(basis, w, domain);
        return Greedy(result.q, allowed, m, options_.tie_tolerance);
      },
      [&](const std::vector<ActionId>& policy) {
        for (std::size_t i = 0; i < t; ++i)
          next_actions[i] = absorbing[i] ? kNoAction : policy[next_states[i]];
        return basis.Assemble(next_states, next_actions);
      },
      &result.policy, summary != nullptr ? *summary : local);
  return result;
}

}  // namespace ggk
