#include "ggk/validation/trial_diagnostics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <set>

#include "ggk/core/random.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/arm_domain.h"
#include "ggk/domains/grid_world.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/validation/experiment_summary.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// A converged run with these (condition, fallback) iterations.
Lspi::Summary History(std::vector<std::pair<double, bool>> iterations) {
  Lspi::Summary s;
  s.termination = Lspi::Termination::kConverged;
  for (const auto& [condition, fallback] : iterations) {
    Lspi::Iteration it;
    it.lstd.condition_estimate = condition;
    it.lstd.fallback_used = fallback;
    s.history.push_back(it);
  }
  s.iterations = static_cast<int>(s.history.size());
  return s;
}

TEST(TrialDiagnostics, ConditionAndRankFlags) {
  RunDiagnostics clean;
  DiagnoseLstd(History({{1e3, false}, {1e7, false}}), &clean);
  EXPECT_THAT(clean.flags, IsEmpty());
  RunDiagnostics bad;
  DiagnoseLstd(History({{1e3, true}, {1e3, false}, {2e8, false}}), &bad);
  EXPECT_THAT(bad.flags, ElementsAre("ill-conditioned", "rank-deficient"));
  EXPECT_THAT(bad.warnings[0], HasSubstr("2e+08"));
  EXPECT_THAT(bad.warnings[1], HasSubstr("1 of 3 iterations"));
  // Only the last iteration's condition counts.
  RunDiagnostics earlier;
  DiagnoseLstd(History({{1e12, false}, {10, false}}), &earlier);
  EXPECT_THAT(earlier.flags, IsEmpty());
}

// Issue 31, item 10: LSPI at its iteration cap, or with a weight change that grows, was unflagged.
TEST(TrialDiagnostics, IterationCapAndGrowingWeightChangesAreFlagged) {
  Lspi::Summary capped = History({{1e3, false}, {1e3, false}});
  capped.termination = Lspi::Termination::kMaxIterations;
  capped.history.back().weight_change = 0.5;
  RunDiagnostics at_cap;
  DiagnoseLstd(capped, &at_cap);
  EXPECT_THAT(at_cap.flags, ElementsAre("max-iterations"));
  EXPECT_THAT(at_cap.warnings[0], HasSubstr("cap of 2 iterations"));
  // A policy cycle is its own termination, not the cap.
  capped.termination = Lspi::Termination::kPolicyCycle;
  RunDiagnostics cycle;
  DiagnoseLstd(capped, &cycle);
  EXPECT_THAT(cycle.flags, IsEmpty());
  // Weight changes 1, 0.1, 0.5: grown 5 times from the smallest earlier one, not flagged;
  // 1, 0.1, 2: grown 20 times, flagged.
  Lspi::Summary growing = History({{1e3, false}, {1e3, false}, {1e3, false}});
  growing.history[0].weight_change = 1.0;
  growing.history[1].weight_change = 0.1;
  growing.history[2].weight_change = 0.5;
  RunDiagnostics mild;
  DiagnoseLstd(growing, &mild);
  EXPECT_THAT(mild.flags, IsEmpty());
  growing.history[2].weight_change = 2.0;
  RunDiagnostics diverging;
  DiagnoseLstd(growing, &diverging);
  EXPECT_THAT(diverging.flags, ElementsAre("weights-diverging"));
  EXPECT_THAT(diverging.warnings[0], HasSubstr("grew from 0.1 to 2"));
}

// A 3 x 3 room on the left with the goal, walled off from a 1-cell-wide room on the right.
const char* kMaze = "G.#.\n..#.\n..#.\n";

TEST(TrialDiagnostics, QRangeGoalsAndUnreachableStates) {
  const GridWorld maze = GridWorld::FromString(kMaze, "split");
  const int n = maze.num_states();
  ASSERT_EQ(n, 9);
  // Samples with rewards 0 and 1 (entering the goal): Q must lie in [0, 1 / (1 - 0.9)] = [0, 10].
  SampleSet samples;
  Rng rng(1);
  StateId into_goal = -1;
  for (StateId s = 0; s < n && into_goal < 0; ++s) {
    for (ActionId a : maze.AllowedActions(s)) {
      const Transition t = maze.Step(s, a, rng);
      if (maze.IsGoal(t.next) && !maze.IsGoal(s)) {
        samples.push_back({s, a, t.reward, t.next, t.absorbing});
        into_goal = s;
        break;
      }
    }
  }
  ASSERT_GE(into_goal, 0);
  Lspi::Result result;
  result.q = Eigen::MatrixXd::Constant(n, 4, 5.0);
  RunDiagnostics ok;
  DiagnoseFiniteRun(maze, samples, Lspi::Summary(), result, 0.9, &ok);
  EXPECT_THAT(ok.flags, IsEmpty());
  // The right room's 3 states cannot reach the goal: a warning, not a flag.
  ASSERT_EQ(ok.warnings.size(), 1u);
  EXPECT_THAT(ok.warnings[0], HasSubstr("3 of 9 states cannot reach a goal"));
  EXPECT_THAT(ok.warnings[0], HasSubstr("cannot exceed 0.625"));  // 5 of the 8 non-goal states
  result.q(4, 2) = 10.5;
  RunDiagnostics high;
  DiagnoseFiniteRun(maze, samples, Lspi::Summary(), result, 0.9, &high);
  EXPECT_THAT(high.flags, ElementsAre("q-out-of-range"));
  result.q(4, 2) = -0.1;
  RunDiagnostics low;
  DiagnoseFiniteRun(maze, samples, Lspi::Summary(), result, 0.9, &low);
  EXPECT_THAT(low.flags, ElementsAre("q-out-of-range"));
  // Disallowed pairs (-infinity) are not out of range.
  result.q(4, 2) = -INFINITY;
  RunDiagnostics allowed;
  DiagnoseFiniteRun(maze, samples, Lspi::Summary(), result, 0.9, &allowed);
  EXPECT_THAT(allowed.flags, IsEmpty());
  // Samples that never enter the goal.
  SampleSet away;
  for (const Sample& x : samples) away.push_back({x.s, x.a, 0.0, x.s, false});
  RunDiagnostics blind;
  DiagnoseFiniteRun(maze, away, Lspi::Summary(), result, 0.9, &blind);
  // Without rewards Q-hat must be 0: the 5s are out of range too.
  EXPECT_THAT(blind.flags, ElementsAre("q-out-of-range", "no-goal-sampled"));
}

// The arm has 16 goals; the samples of 50 random walks enter some of them. The oracle counts the
// distinct next states of rewarded transitions (entering a goal is the only reward).
TEST(TrialDiagnostics, GoalsEnteredCountsDistinctRewardedNextStates) {
  const ArmDomain arm =
      ArmDomain::FromFile(testing::SourcePath("data/arm/paper.json"), ArmDomain::Options());
  int distinct_counts = 0;
  std::set<int> seen_counts;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    RandomWalkSampler::Options options;
    options.num_walks = 10;
    options.walk_length = 300;
    Rng rng(seed);
    const SampleSet samples = RandomWalkSampler(options).Sample(arm, rng);
    std::set<StateId> rewarded;
    for (const Sample& x : samples)
      if (x.r > 0) rewarded.insert(x.s_next);
    EXPECT_EQ(GoalsEntered(arm, samples), static_cast<int>(rewarded.size())) << seed;
    seen_counts.insert(static_cast<int>(rewarded.size()));
    ++distinct_counts;
  }
  EXPECT_EQ(distinct_counts, 4);
  EXPECT_GE(seen_counts.size(), 2u);  // the count varies with the walks
  EXPECT_EQ(GoalsEntered(arm, SampleSet()), 0);
}

TEST(TrialDiagnostics, VisitedStatesInTwoComponentsFlagTheGraph) {
  const GridWorld maze = GridWorld::FromString(kMaze, "split");
  Rng rng(2);
  // One walk on each side of the wall.
  SampleSet left;
  SampleSet both;
  for (StateId s = 0; s < maze.num_states(); ++s) {
    for (ActionId a : maze.AllowedActions(s)) {
      const Transition t = maze.Step(s, a, rng);
      const Sample x{s, a, t.reward, t.next, t.absorbing};
      both.push_back(x);
      if (maze.x(s) < 2) left.push_back(x);
    }
  }
  RunDiagnostics one;
  DiagnoseSampleGraph(left, BuildSampleGraph(left, maze, SampleGraphOptions()), &one);
  EXPECT_THAT(one.flags, IsEmpty());
  RunDiagnostics two;
  DiagnoseSampleGraph(both, BuildSampleGraph(both, maze, SampleGraphOptions()), &two);
  EXPECT_THAT(two.flags, ElementsAre("graph-disconnected"));
  EXPECT_THAT(two.warnings[0], HasSubstr("2 components"));
  EXPECT_EQ(JoinFlags({"a", "b"}), "a;b");
  EXPECT_EQ(JoinFlags({}), "");
}

TEST(TrialDiagnostics, SummaryHasPercentilesAndFlaggedCounts) {
  std::vector<TrialRecord> records;
  for (int t = 0; t < 5; ++t) {
    TrialRecord r;
    r.trial = t;
    r.goal = "absorbing";
    r.method = "GGK";
    r.kernels = 10;
    r.mse = 10.0 * (t + 1);  // 10, 20, 30, 40, 50
    r.fraction_optimal = 0.5;
    r.fraction_locally_optimal = 0.75;
    r.flags = t == 4 ? "ill-conditioned" : "";
    records.push_back(r);
  }
  const std::vector<SummaryRow> rows = Summarize(records);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].mse.mean, 30.0);
  EXPECT_EQ(rows[0].mse.median, 30.0);
  EXPECT_DOUBLE_EQ(rows[0].mse.p10, 14.0);
  EXPECT_DOUBLE_EQ(rows[0].mse.p90, 46.0);
  EXPECT_DOUBLE_EQ(rows[0].mse.se, std::sqrt(250.0 / 5.0));
  EXPECT_EQ(rows[0].flagged, 1);
  EXPECT_TRUE(std::isnan(rows[0].success_rate.mean));
  const std::string csv = SummaryCsv(rows);
  EXPECT_THAT(csv, HasSubstr("mse_mean,mse_std,mse_se,mse_median,mse_p10,mse_p90,"));
  EXPECT_THAT(csv, HasSubstr(",flagged,"));
  EXPECT_THAT(csv, HasSubstr(",30,"));
}

}  // namespace
}  // namespace ggk
