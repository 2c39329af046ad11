#pragma once
/// \file
/// Following a continuous model's greedy policy in a continuous domain: the Khepera test (paper
/// Figure 17) and map building (Figure 19).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/random.h"
#include "ggk/solvers/continuous_model.h"

namespace ggk {

/// One step of a roll-out.
struct ContinuousStep {
  /// The state before the step and the greedy action taken there.
  Eigen::VectorXd state;
  ActionId action = kNoAction;
  double reward = 0.0;
  bool failed = false;
  /// The step ended the episode.
  bool terminal = false;
  /// ContinuousEpisode::Describe() before the step (the Khepera's pose).
  std::vector<double> description;
};

/// The greedy action of `model` at state s (ContinuousLspi::Greedy; all actions allowed).
ActionId GreedyContinuousAction(const ContinuousModel& model, const Eigen::VectorXd& s);

/// A policy on continuous states: the action to take in s.
using ContinuousPolicy = std::function<ActionId(const Eigen::VectorXd&)>;

/// Follows `policy` for at most `steps` steps from the episode's state, ending after a terminal
/// step, and with `stop_on_failure` after the first failed step (which is recorded).
std::vector<ContinuousStep> FollowContinuousPolicy(const ContinuousPolicy& policy,
                                                   ContinuousEpisode& episode, int steps,
                                                   bool stop_on_failure, Rng& rng);
/// The same with `model`'s greedy policy. \throws InvalidArgument when the model's dimension
/// differs from the episode's.
std::vector<ContinuousStep> FollowContinuousPolicy(const ContinuousModel& model,
                                                   ContinuousEpisode& episode, int steps,
                                                   bool stop_on_failure, Rng& rng);

/// The domain's test protocol (ContinuousTestProtocol): each repetition starts at the test start,
/// stops at the first failed step or a terminal one, and scores the protocol's score of the
/// steps before a failure.
struct ContinuousTestResult {
  /// Mean score over the repetitions.
  double score = 0.0;
  std::vector<double> scores;
  /// Repetitions that ended in a failure (a collision, a fall) before the step cap.
  int failures = 0;
  /// Repetitions that ended in a terminal step that did not fail (the goal reached).
  int successes = 0;
  /// Mean number of steps taken per repetition.
  double mean_steps = 0.0;
};
/// \throws InvalidArgument when the domain defines no test.
ContinuousTestResult TestContinuousPolicy(const ContinuousPolicy& policy,
                                          const ContinuousDomain& domain, Rng& rng);
/// The same with `model`'s greedy policy. \throws InvalidArgument when the model's sizes differ
/// from the domain's.
ContinuousTestResult TestContinuousPolicy(const ContinuousModel& model,
                                          const ContinuousDomain& domain, Rng& rng);

/// Writes a roll-out as CSV: step, the domain's description columns (x,y,heading_deg for the
/// Khepera), the state columns, action, reward, failed. Atomic.
void WriteContinuousTrajectory(const std::string& path, const ContinuousDomain& domain,
                               const ContinuousModel& model,
                               const std::vector<ContinuousStep>& steps);

}  // namespace ggk
