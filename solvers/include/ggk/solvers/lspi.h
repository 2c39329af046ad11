#pragma once
/// \file
/// Least-squares policy iteration (Lagoudakis & Parr 2003; paper section 2.2; docs/notation.md,
/// "LSPI").

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "ggk/bases/state_action_basis.h"
#include "ggk/core/domain.h"
#include "ggk/core/number_rule.h"
#include "ggk/core/sample_set.h"
#include "ggk/solvers/exact_solution.h"
#include "ggk/solvers/lstdq.h"

namespace ggk {

/// LSPI: w_0 = 0, so pi_0 takes the lowest allowed action; pi_{t+1} is greedy in
/// Q-hat(., .; w_t) over allowed actions (lowest index on ties within tie_tolerance); w_{t+1} is
/// the LSTD-Q solution for pi_{t+1}. Stops when ||w_{t+1} - w_t||_2 < weight_tolerance
/// (converged), when the new policy equals an earlier one that is not the current one (cycle), or
/// after max_iterations.
class Lspi {
 public:
  struct Iteration;

  /// The rule of max_iterations, read by Options::Validate, the config and --max-iterations.
  static constexpr NumberRule kMaxIterationsRule{1, 10000, false, false, true};

  struct Options {
    /// Cap on policy-evaluation steps, >= 1 (the reference default: 20).
    int max_iterations = 20;
    /// Weight-change stopping tolerance, > 0.
    double weight_tolerance = 1e-5;
    /// Q-hat values within this of the best count as tied.
    double tie_tolerance = kDefaultTieTolerance;
    LstdQ::Options lstd;
    /// Called after each iteration with it, its number (from 1) and the milliseconds since the
    /// run started (the command line prints progress from it); empty: nothing is called.
    std::function<void(const Iteration& iteration, int number, double elapsed_ms)> progress;
    void Validate() const;
  };

  enum class Termination { kConverged, kPolicyCycle, kMaxIterations };

  struct Iteration {
    /// ||w_t - w_{t-1}||_2.
    double weight_change = 0.0;
    /// States whose greedy action changed after this evaluation.
    int policy_changes = 0;
    LstdQ::Summary lstd;
    /// w_t, for learning curves (ggk lspi --history --json scores each iteration's policy).
    Eigen::VectorXd weights;
  };

  struct Summary {
    Termination termination = Termination::kMaxIterations;
    int iterations = 0;
    std::vector<Iteration> history;
    double time_ms = 0.0;
    std::string message;
  };

  struct Result {
    /// k weights, index a + j m (Eq. 14 layout).
    Eigen::VectorXd weights;
    /// Q-hat(s, a) for every state and action; -infinity where a is disallowed.
    Eigen::MatrixXd q;
    /// Greedy policy of the final weights; kNoAction in states without allowed actions.
    std::vector<ActionId> policy;
  };

  explicit Lspi(const Options& options);

  /// Runs LSPI with `basis` on `samples` of `domain` (used only for the allowed actions).
  /// \throws InvalidArgument when the samples do not fit the domain or the basis.
  Result Run(const StateActionBasis& basis, const SampleSet& samples, const Domain& domain,
             double gamma, Summary* summary = nullptr) const;

  /// Q-hat(s, a; w) for all states and actions (-infinity where disallowed).
  static Eigen::MatrixXd QValues(const StateActionBasis& basis, const Eigen::VectorXd& weights,
                                 const Domain& domain);

 private:
  Options options_;
};

std::string ToString(Lspi::Termination termination);

}  // namespace ggk
