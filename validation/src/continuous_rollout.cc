#include "ggk/validation/continuous_rollout.h"

#include <fmt/format.h>

#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/solvers/continuous_lspi.h"

namespace ggk {

ActionId GreedyContinuousAction(const ContinuousModel& model, const Eigen::VectorXd& s) {
  const ContinuousKernelBasis::PointMatrix row = s.transpose();
  return ContinuousLspi::Greedy(model.QValues(row))[0];
}

std::vector<ContinuousStep> FollowContinuousPolicy(const ContinuousPolicy& policy,
                                                   ContinuousEpisode& episode, int steps,
                                                   bool stop_on_failure, Rng& rng) {
  std::vector<ContinuousStep> out;
  for (int k = 0; k < steps; ++k) {
    ContinuousStep step;
    step.state = episode.state();
    step.description = episode.Describe();
    step.action = policy(step.state);
    const ContinuousTransition t = episode.Step(step.action, rng);
    step.reward = t.reward;
    step.failed = t.failed;
    step.terminal = t.terminal;
    out.push_back(std::move(step));
    if ((t.failed && stop_on_failure) || t.terminal) break;
  }
  return out;
}

std::vector<ContinuousStep> FollowContinuousPolicy(const ContinuousModel& model,
                                                   ContinuousEpisode& episode, int steps,
                                                   bool stop_on_failure, Rng& rng) {
  if (episode.state().size() != model.basis().dimension()) {
    throw InvalidArgument(fmt::format("the model has {} state components, the domain {}",
                                      model.basis().dimension(), episode.state().size()));
  }
  return FollowContinuousPolicy(
      [&](const Eigen::VectorXd& s) { return GreedyContinuousAction(model, s); }, episode, steps,
      stop_on_failure, rng);
}

ContinuousTestResult TestContinuousPolicy(const ContinuousPolicy& policy,
                                          const ContinuousDomain& domain, Rng& rng) {
  const ContinuousTestProtocol* test = domain.test_protocol();
  if (test == nullptr)
    throw InvalidArgument(fmt::format("{} defines no test start", domain.name()));
  ContinuousTestResult result;
  for (int r = 0; r < test->repetitions; ++r) {
    std::unique_ptr<ContinuousEpisode> episode = domain.ResetToTestStart(rng);
    const std::vector<ContinuousStep> steps =
        FollowContinuousPolicy(policy, *episode, test->steps, true, rng);
    double score = 0.0;
    for (const ContinuousStep& s : steps) {
      if (s.failed) break;
      score += test->score == ContinuousTestScore::kRewardSum ? s.reward : 1.0;
    }
    if (!steps.empty() && steps.back().failed) ++result.failures;
    if (!steps.empty() && steps.back().terminal && !steps.back().failed) ++result.successes;
    result.scores.push_back(score);
    result.score += score / test->repetitions;
    result.mean_steps += static_cast<double>(steps.size()) / test->repetitions;
  }
  return result;
}

ContinuousTestResult TestContinuousPolicy(const ContinuousModel& model,
                                          const ContinuousDomain& domain, Rng& rng) {
  if (model.num_actions() != domain.num_actions()) {
    throw InvalidArgument(fmt::format("the model has {} actions, {} has {}", model.num_actions(),
                                      domain.name(), domain.num_actions()));
  }
  if (model.basis().dimension() != domain.dimension()) {
    throw InvalidArgument(fmt::format("the model has {} state components, {} has {}",
                                      model.basis().dimension(), domain.name(),
                                      domain.dimension()));
  }
  return TestContinuousPolicy(
      [&](const Eigen::VectorXd& s) { return GreedyContinuousAction(model, s); }, domain, rng);
}

void WriteContinuousTrajectory(const std::string& path, const ContinuousDomain& domain,
                               const ContinuousModel& model,
                               const std::vector<ContinuousStep>& steps) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "step";
    for (const std::string& name : domain.DescriptionNames()) out << ',' << name;
    for (const std::string& name : model.state_names()) out << ',' << name;
    out << ",action,reward,failed\n";
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const ContinuousStep& s = steps[k];
      out << k;
      for (double v : s.description) out << fmt::format(",{}", v);
      for (Eigen::Index i = 0; i < s.state.size(); ++i) out << fmt::format(",{}", s.state[i]);
      out << fmt::format(",{},{},{}\n", model.action_names()[static_cast<std::size_t>(s.action)],
                         s.reward, s.failed ? 1 : 0);
    }
  });
}

}  // namespace ggk
