#pragma once
/// \file
/// The ContinuousDomain interface: an environment whose states are real vectors (the Khepera's
/// eight sensor values, a user's simulator). Unlike Domain it has no finite true model: it can
/// only be reset and stepped, like a simulator.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ggk/core/random.h"
#include "ggk/core/types.h"

namespace ggk {

/// One step of a continuous domain.
struct ContinuousTransition {
  Eigen::VectorXd next;
  double reward = 0.0;
  /// The step ended the episode: LSTD-Q uses zero next-state features.
  bool terminal = false;
  /// The step failed (the Khepera collided): a policy test stops here and the step's reward does
  /// not count.
  bool failed = false;
};

/// What a policy test scores: the sum of the rewards before the first failed step (the Khepera,
/// mountain car's negated steps to the goal), or the number of steps before it (the inverted
/// pendulum's balancing steps).
enum class ContinuousTestScore { kRewardSum, kStepsBeforeFailure };

/// How a continuous domain's policies are tested when it defines a test: from the domain's test
/// start, follow the greedy policy for at most `steps` steps, stopping at the first failed step
/// or a terminal one; the score is `score` of the steps before a failure. Each test is repeated
/// `repetitions` times with independent noise and the scores averaged (the paper's Khepera: 150
/// steps, stop on collision, 5 repetitions).
struct ContinuousTestProtocol {
  int steps = 0;
  int repetitions = 1;
  ContinuousTestScore score = ContinuousTestScore::kRewardSum;
};

/// A running episode: the current state and a step function. Owns the simulator's hidden state
/// (the Khepera's pose); not thread-safe, one per thread.
class ContinuousEpisode {
 public:
  virtual ~ContinuousEpisode() = default;
  /// The observed state s (dimension() components).
  virtual const Eigen::VectorXd& state() const = 0;
  /// Takes action a with the noise of rng. \throws InvalidArgument when a is out of range.
  virtual ContinuousTransition Step(ActionId a, Rng& rng) = 0;
  /// Hidden quantities for trajectory tables (the Khepera: x, y, heading), one per
  /// ContinuousDomain::DescriptionNames() entry.
  virtual std::vector<double> Describe() const { return {}; }
};

/// A continuous-state environment. Implementations are immutable after construction and safe to
/// share between threads; the state of a run lives in a ContinuousEpisode.
class ContinuousDomain {
 public:
  virtual ~ContinuousDomain() = default;
  virtual std::string name() const = 0;
  /// d, the number of state components.
  virtual int dimension() const = 0;
  virtual int num_actions() const = 0;
  /// Lower-case action name used in files and on the command line, for example "forward".
  virtual std::string ActionName(ActionId a) const = 0;
  /// Names of the state components ("s1".."s8" for the Khepera's sensors).
  virtual std::vector<std::string> StateNames() const;
  /// Whether a may be taken in state s (all actions by default).
  virtual bool IsAllowed(const Eigen::VectorXd& /*s*/, ActionId /*a*/) const { return true; }
  /// A new episode at a random start drawn with rng (the random-walk sampler's series start).
  virtual std::unique_ptr<ContinuousEpisode> Reset(Rng& rng) const = 0;
  /// A new episode at the domain's fixed test start, or nullptr when it defines none.
  virtual std::unique_ptr<ContinuousEpisode> ResetToTestStart(Rng& /*rng*/) const {
    return nullptr;
  }
  /// The domain's policy test, or nullptr when it defines none.
  virtual const ContinuousTestProtocol* test_protocol() const { return nullptr; }
  /// Column names of ContinuousEpisode::Describe(), empty by default.
  virtual std::vector<std::string> DescriptionNames() const { return {}; }
};

}  // namespace ggk
