#include "ggk/validation/trial_diagnostics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "ggk/graph/components.h"

namespace ggk {

void RunDiagnostics::Add(std::string flag, std::string warning) {
  if (std::find(flags.begin(), flags.end(), flag) == flags.end()) flags.push_back(std::move(flag));
  warnings.push_back(std::move(warning));
}

void DiagnoseLstd(const Lspi::Summary& summary, RunDiagnostics* out) {
  if (summary.history.empty()) return;
  const double condition = summary.history.back().lstd.condition_estimate;
  if (condition > kIllConditioned) {
    out->Add(
        "ill-conditioned",
        fmt::format("LSTD-Q's condition estimate is {:.3g} in the last iteration (above {:g}): "
                    "the weights may be dominated by rounding",
                    condition, kIllConditioned));
  }
  const Lspi::Iteration& last = summary.history.back();
  if (summary.termination == Lspi::Termination::kMaxIterations) {
    out->Add("max-iterations",
             fmt::format("LSPI stopped at its cap of {} iterations without converging (last "
                         "weight change {:.3g}, {} policy changes): raise --max-iterations or "
                         "read the policy as unfinished",
                         summary.iterations, last.weight_change, last.policy_changes));
  }
  // The weight change should shrink; grown tenfold from its smallest earlier value, the
  // iteration is moving away from a fixed point.
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < summary.history.size(); ++i)
    smallest = std::min(smallest, summary.history[i].weight_change);
  if (summary.history.size() >= 3 && last.weight_change > kDivergingGrowth * smallest &&
      last.weight_change > 0.0) {
    out->Add("weights-diverging",
             fmt::format("LSPI's weight change grew from {:.3g} to {:.3g} in the last iteration "
                         "(more than {:g} times): the iteration diverges",
                         smallest, last.weight_change, kDivergingGrowth));
  }
  int fallbacks = 0;
  for (const Lspi::Iteration& it : summary.history) fallbacks += it.lstd.fallback_used ? 1 : 0;
  if (fallbacks > 0) {
    out->Add("rank-deficient",
             fmt::format("LSTD-Q's system was rank deficient in {} of {} iterations: the "
                         "minimum-norm solution was used",
                         fallbacks, summary.history.size()));
  }
}

int GoalsEntered(const Domain& domain, const SampleSet& samples) {
  std::vector<std::uint8_t> entered(static_cast<std::size_t>(domain.num_states()), 0);
  int count = 0;
  for (const Sample& x : samples) {
    if (x.s_next < 0 || x.s_next >= domain.num_states() || !domain.IsGoal(x.s_next)) continue;
    if (!entered[x.s_next]) ++count;
    entered[x.s_next] = 1;
  }
  return count;
}

void DiagnoseFiniteRun(const Domain& domain, const SampleSet& samples, const Lspi::Summary& summary,
                       const Lspi::Result& result, double gamma, RunDiagnostics* out) {
  DiagnoseLstd(summary, out);
  double r_min = 0.0;
  double r_max = 0.0;
  for (const Sample& x : samples) {
    r_min = std::min(r_min, x.r);
    r_max = std::max(r_max, x.r);
  }
  const bool goal_sampled = GoalsEntered(domain, samples) > 0;
  const double low = r_min / (1.0 - gamma);
  const double high = r_max / (1.0 - gamma);
  const double slack = 1e-9 * (1.0 + std::max(std::abs(low), std::abs(high)));
  double q_min = INFINITY;
  double q_max = -INFINITY;
  for (Eigen::Index i = 0; i < result.q.size(); ++i) {
    const double q = result.q.data()[i];
    if (std::isinf(q) && q < 0) continue;  // a disallowed pair
    q_min = std::min(q_min, q);
    q_max = std::max(q_max, q);
  }
  if (q_min < low - slack || q_max > high + slack) {
    out->Add("q-out-of-range",
             fmt::format("Q-hat spans [{:.4g}, {:.4g}], outside [{:.4g}, {:.4g}] that rewards in "
                         "[{:.4g}, {:.4g}] allow at gamma {}",
                         q_min, q_max, low, high, r_min, r_max, gamma));
  }
  if (!goal_sampled && !domain.goals().empty()) {
    out->Add("no-goal-sampled", "no sample enters a goal: LSPI learns nothing about reaching one");
  }
  int cut_off = 0;
  int scored = 0;
  const auto distance = domain.DistanceToGoal();
  for (StateId s = 0; s < domain.num_states(); ++s) {
    cut_off += distance[s] < 0 ? 1 : 0;
    scored += domain.IsGoal(s) ? 0 : 1;
  }
  if (cut_off > 0) {
    // EvaluatePolicy counts such a state as not optimal: no policy enters a goal from it.
    out->warnings.push_back(fmt::format(
        "{} of {} states cannot reach a goal (every action is optimal there, but none reaches a "
        "goal): the fraction of optimal states cannot exceed {:.4g}",
        cut_off, domain.num_states(),
        static_cast<double>(scored - cut_off) / static_cast<double>(std::max(scored, 1))));
  }
}

void DiagnoseSampleGraph(const SampleSet& samples, const Graph& graph, RunDiagnostics* out) {
  const std::vector<int> label = ComponentLabels(graph);
  std::set<int> seen;
  for (const Sample& x : samples) {
    seen.insert(label[static_cast<std::size_t>(x.s)]);
    seen.insert(label[static_cast<std::size_t>(x.s_next)]);
  }
  if (seen.size() > 1) {
    out->Add("graph-disconnected",
             fmt::format("the visited states fall into {} components of the sample graph: "
                         "geodesic kernels are 0 between them",
                         seen.size()));
  }
}

std::string JoinFlags(const std::vector<std::string>& flags) {
  std::string out;
  for (const std::string& f : flags) {
    if (!out.empty()) out += ';';
    out += f;
  }
  return out;
}

}  // namespace ggk
