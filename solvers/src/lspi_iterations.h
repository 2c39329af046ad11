#pragma once
// The one LSPI loop (private to ggk::solvers): discrete LSPI (Lspi::Run) and continuous LSPI
// (ContinuousLspi::Run) differ only in how a policy is made greedy and how the next-state features
// follow from it.

#include <fmt/format.h>

#include <utility>
#include <vector>

#include "ggk/core/stopwatch.h"
#include "ggk/solvers/lspi.h"

namespace ggk::internal {

// Runs LSPI from w_0 = 0 and `policy` (greedy in w_0, given by the caller). Each iteration builds
// phi_next = next_features(policy), solves LSTD-Q, and sets policy = greedy(w). `policy` holds
// the final greedy policy on return; the weights are returned. Stopping rules: Lspi's.
template <typename Greedy, typename NextFeatures>
Eigen::VectorXd RunLspiIterations(const Lspi::Options& options, const BlockFeatures& phi,
                                  const Eigen::VectorXd& rewards, const Eigen::VectorXd* counts,
                                  double gamma, const Greedy& greedy,
                                  const NextFeatures& next_features, std::vector<ActionId>* policy,
                                  Lspi::Summary& s) {
  const Stopwatch started;
  const LstdQ lstd(options.lstd);
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(phi.num_features());
  std::vector<std::vector<ActionId>> seen = {*policy};
  // Phi^T Phi and Phi^T r are the same in every iteration.
  const LstdQFixedTerms fixed = PrepareLstdQ(phi, rewards, counts);
  s = Lspi::Summary();
  while (s.iterations < options.max_iterations) {
    ++s.iterations;
    // A reference when next_features returns one (continuous LSPI reuses its blocks).
    const BlockFeatures& phi_next = next_features(*policy);
    Lspi::Iteration iteration;
    const Eigen::VectorXd w =
        lstd.Solve(phi, phi_next, rewards, gamma, &iteration.lstd, counts, &fixed);
    iteration.weight_change = (w - weights).norm();
    iteration.weights = w;
    weights = w;
    std::vector<ActionId> improved = greedy(w);
    for (std::size_t x = 0; x < improved.size(); ++x)
      iteration.policy_changes += improved[x] != (*policy)[x] ? 1 : 0;
    s.history.push_back(iteration);
    if (options.progress) options.progress(s.history.back(), s.iterations, started.ElapsedMs());
    if (iteration.weight_change < options.weight_tolerance) {
      s.termination = Lspi::Termination::kConverged;
      *policy = std::move(improved);
      break;
    }
    bool cycle = false;
    for (std::size_t k = 0; k + 1 < seen.size(); ++k) cycle = cycle || seen[k] == improved;
    *policy = std::move(improved);
    if (cycle) {
      s.termination = Lspi::Termination::kPolicyCycle;
      break;
    }
    seen.push_back(*policy);
    s.termination = Lspi::Termination::kMaxIterations;
  }
  s.time_ms = started.ElapsedMs();
  s.message = fmt::format("LSPI stopped ({}) after {} iterations, last weight change {:.3g}",
                          ToString(s.termination), s.iterations,
                          s.history.empty() ? 0.0 : s.history.back().weight_change);
  return weights;
}

}  // namespace ggk::internal
