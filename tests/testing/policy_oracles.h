#pragma once
// Independent oracles for policies on a domain's true model.

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/mdp.h"
#include "ggk/core/random.h"
#include "ggk/core/sample_set.h"

namespace ggk::testing {

/// V^pi of the true model by a dense solve of (I - gamma P_pi) V = r_pi; states whose action is
/// not allowed (goals) are terminal, V = 0.
inline Eigen::VectorXd TruePolicyValue(const Domain& domain, const std::vector<ActionId>& policy,
                                       double gamma) {
  const Mdp mdp = domain.TrueMdp(gamma);
  const int n = domain.num_states();
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  for (StateId s = 0; s < n; ++s) {
    if (!domain.IsAllowed(s, policy[s])) continue;
    r[s] = mdp.reward(s, policy[s]);
    for (Eigen::SparseMatrix<double, Eigen::RowMajor, int>::InnerIterator it(
             mdp.transitions(policy[s]), s);
         it; ++it) {
      m(s, it.col()) -= gamma * it.value();
    }
  }
  return m.partialPivLu().solve(r);
}

/// Every allowed (s, a) of a deterministic domain sampled once: P-hat is then the true model.
inline SampleSet FullCoverage(const Domain& domain, std::uint64_t seed) {
  Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kSampling);
  std::vector<Sample> samples;
  for (StateId s = 0; s < domain.num_states(); ++s) {
    for (ActionId a = 0; a < domain.num_actions(); ++a) {
      if (!domain.IsAllowed(s, a)) continue;
      const Transition t = domain.Step(s, a, rng);
      samples.push_back({s, a, t.reward, t.next, t.absorbing});
    }
  }
  return SampleSet(std::move(samples));
}

}  // namespace ggk::testing
