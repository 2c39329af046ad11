// RunTunedTrial with the policy-value search (docs/tuning.md): the run it keeps is LSPI at the
// chosen width, every score it saw is the estimated value of that width's greedy policy, and the
// search is deterministic and within its budget.

#include "ggk/validation/tuned_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ggk/bases/center_selection.h"
#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/kernel_distances.h"
#include "ggk/core/error.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/merged_transitions.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/grid_world.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/solvers/estimated_policy_value.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/solvers/width_search.h"
#include "ggk/validation/trial.h"
#include "testing/policy_oracles.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

struct TuningCase {
  GridWorld maze;
  SampleSet samples;
  ExactSolution exact;
  MethodSpec method;
};

TuningCase Make(const std::string& name, std::uint64_t seed, int kernels) {
  GridWorld maze = GridWorld::FromFile(testing::MazePath(name));
  RandomWalkSampler::Options sampling;
  sampling.num_walks = 20;
  sampling.walk_length = 200;
  Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kSampling);
  SampleSet samples = RandomWalkSampler(sampling).Sample(maze, rng);
  ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
  MethodSpec method = MethodForBasis("ggk", kernels, 5.0, "", "", maze.num_states());
  return {std::move(maze), std::move(samples), std::move(exact), method};
}

WidthTuner::Options PolicyValue() {
  WidthTuner::Options tuning;
  tuning.objective = WidthObjective::kPolicyValue;
  tuning.min_sigma = 0.5;
  tuning.max_sigma = 30.0;
  return tuning;
}

// LSPI with s.method at width sigma and support C, as RunTrial gives it (seed 7).
TrialResult RunAt(const TuningCase& s, double sigma, double support) {
  MethodSpec m = s.method;
  m.basis.sigma = sigma;
  m.basis.support = support;
  return RunTrial(m, s.maze, s.samples, s.exact, 0.9, 7, 0);
}

// The kept run is LSPI at the chosen width, as RunTrial gives it (the same method, seed 7).
void ExpectKeptRunIsRunTrialAtTheWidth(const TuningCase& s, const TunedTrialResult& r) {
  const TrialResult direct = RunAt(s, r.sigmas[0], s.method.basis.support);
  EXPECT_EQ(direct.lspi.weights, r.trial.lspi.weights);
  EXPECT_EQ(direct.metrics.fraction_optimal, r.trial.metrics.fraction_optimal);
}

TEST(PolicyValueTuning, KeepsLspiAtTheBestWidthItScored) {
  for (const std::string name : {"sutton", "three_room"}) {
    SCOPED_TRACE(name);
    const TuningCase s = Make(name, 3, 10);
    const TunedTrialResult r =
        RunTunedTrial(s.method, PolicyValue(), s.maze, s.samples, s.exact, 0.9, 7, 0);
    ASSERT_EQ(r.sigmas.size(), 1u);
    const WidthSearchOptions search;
    EXPECT_EQ(r.evaluations, static_cast<int>(r.scan.size()));
    EXPECT_LE(r.evaluations, search.grid + search.refine + 1);
    double best = r.scan.front().second;
    for (const auto& [sigma, score] : r.scan) best = std::max(best, score);
    EXPECT_EQ(r.objective_after, best);
    ExpectKeptRunIsRunTrialAtTheWidth(s, r);
    // Every score is the estimated value of that width's greedy policy, recomputed here.
    const MergedTransitions merged = MergedTransitions::Of(s.samples);
    for (std::size_t i = 0; i < r.scan.size(); i += 3) {
      const TrialResult run = RunAt(s, r.scan[i].first, s.method.basis.support);
      EXPECT_EQ(EstimatedPolicyValue::Of(merged, s.maze.num_states(), run.lspi.policy, 0.9).mean,
                r.scan[i].second);
    }
  }
}

// With a compact support the search runs LSPI on the cut kernels: its kept run equals RunTrial
// with the same support at the chosen width (bounded searches, an independent path to the same
// features), every score is that width's cut-kernel policy value, and the cut features are
// sparse. Ceres objectives and the per-kernel refinement, which differentiate full kernels, are
// refused by name.
TEST(PolicyValueTuning, TunesCompactSupportOnTheCutKernels) {
  TuningCase s = Make("three_room", 3, 12);
  s.method.basis.support = 2.0;
  const TunedTrialResult r =
      RunTunedTrial(s.method, PolicyValue(), s.maze, s.samples, s.exact, 0.9, 7, 0);
  ASSERT_EQ(r.sigmas.size(), 1u);
  ExpectKeptRunIsRunTrialAtTheWidth(s, r);
  EXPECT_LT(r.trial.basis_nonzeros, std::int64_t{12} * s.maze.num_states());
  const MergedTransitions merged = MergedTransitions::Of(s.samples);
  bool differs_from_full = false;
  for (std::size_t i = 0; i < r.scan.size(); i += 4) {
    const TrialResult run = RunAt(s, r.scan[i].first, s.method.basis.support);
    EXPECT_EQ(EstimatedPolicyValue::Of(merged, s.maze.num_states(), run.lspi.policy, 0.9).mean,
              r.scan[i].second);
    const TrialResult full = RunAt(s, r.scan[i].first, kFullSupport);
    differs_from_full = differs_from_full || full.lspi.weights != run.lspi.weights;
  }
  EXPECT_TRUE(differs_from_full);  // the cut is really applied
  WidthTuner::Options ceres = PolicyValue();
  ceres.objective = WidthObjective::kCvTd;
  EXPECT_THAT([&] { RunTunedTrial(s.method, ceres, s.maze, s.samples, s.exact, 0.9, 7, 0); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr(
                  "a compact support (C = 2) is tuned by policy-value with one width only: cv-td "
                  "differentiates full kernels")));
  WidthTuner::Options per_kernel = PolicyValue();
  per_kernel.per_kernel = true;
  EXPECT_THAT([&] { RunTunedTrial(s.method, per_kernel, s.maze, s.samples, s.exact, 0.9, 7, 0); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("the per-kernel refinement (cv-td) differentiates")));
}

// When every (s, a) is sampled, the estimated model is the true one, so the width the search
// keeps is, among the widths it tried, the one whose greedy policy has the largest true mean value
// (an independent dense solve of the true model).
TEST(PolicyValueTuning, WithAnExactModelKeepsTheTrulyBestWidthItTried) {
  for (const std::string name : {"sutton", "three_room"}) {
    SCOPED_TRACE(name);
    const GridWorld maze = GridWorld::FromFile(testing::MazePath(name));
    const SampleSet samples = testing::FullCoverage(maze, 2);
    const ExactSolution exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
    const MethodSpec method = MethodForBasis("ggk", 10, 5.0, "", "", maze.num_states());
    const TunedTrialResult r =
        RunTunedTrial(method, PolicyValue(), maze, samples, exact, 0.9, 4, 0);
    // The mean over the states the samples start from: all but the goals, which have no move.
    const auto true_mean = [&](const std::vector<ActionId>& policy) {
      const Eigen::VectorXd v = testing::TruePolicyValue(maze, policy, 0.9);
      double sum = 0.0;
      int states = 0;
      for (StateId s = 0; s < maze.num_states(); ++s) {
        if (maze.IsGoal(s)) continue;
        sum += v[s];
        ++states;
      }
      return sum / states;
    };
    const double chosen = true_mean(r.trial.lspi.policy);
    for (const auto& [sigma, score] : r.scan) {
      MethodSpec m = method;
      m.basis.sigma = sigma;
      const TrialResult run = RunTrial(m, maze, samples, exact, 0.9, 4, 0);
      EXPECT_LE(true_mean(run.lspi.policy), chosen + 1e-8) << "sigma " << sigma;
      // Every state is sampled, so the score is the true mean value.
      EXPECT_NEAR(score, true_mean(run.lspi.policy), 1e-8) << "sigma " << sigma;
    }
  }
}

// A layout whose best width is known in closed form: a corridor with the goal at its end and one
// kernel, on the goal. With every (s, a) sampled and the shift extension, Q-hat(s, a) =
// w K(d(s') ), so for w > 0 the greedy policy steps toward the goal whatever sigma is: every width
// is best, with the closed-form score mean_{d = 1..N-1} gamma^(d - 1) (reward 1 on entering the
// goal), and the search keeps the middle of the plateau, the grid's geometric middle
// sqrt(min_sigma max_sigma). The widths stay within [4, 30], where on 16 cells the two moves'
// kernel values differ by more than 1e-3 everywhere: far above GreedyAction's tie tolerance, which
// narrower kernels fall under far from the goal (their policies then take the lowest action).
TEST(PolicyValueTuning, OnACorridorEveryWidthIsBestAndTheSearchKeepsTheMiddle) {
  const int length = 16;
  const GridWorld corridor =
      GridWorld::FromString(std::string(length - 1, '.') + "G\n", "corridor");
  const SampleSet samples = testing::FullCoverage(corridor, 1);
  const ExactSolution exact = SolveExactly(corridor.TrueMdp(0.9), ExactSolverOptions());
  const MethodSpec method = MethodForBasis("ggk", 1, 5.0, "", "", corridor.num_states());
  WidthTuner::Options tuning = PolicyValue();
  tuning.min_sigma = 4.0;
  const TunedTrialResult r = RunTunedTrial(method, tuning, corridor, samples, exact, 0.9, 1, 0);
  double closed_form = 0.0;
  for (int d = 1; d < length; ++d) closed_form += std::pow(0.9, d - 1) / (length - 1);
  const WidthSearchOptions search;
  ASSERT_EQ(r.scan.size(), static_cast<std::size_t>(search.grid));
  for (const auto& [sigma, score] : r.scan) EXPECT_NEAR(score, closed_form, 1e-12) << sigma;
  ASSERT_EQ(r.sigmas.size(), 1u);
  EXPECT_NEAR(r.sigmas[0], std::sqrt(4.0 * 30.0), 1e-12);
  EXPECT_EQ(r.trial.metrics.fraction_optimal, 1.0);
}

TEST(PolicyValueTuning, IsDeterministic) {
  const TuningCase s = Make("sutton", 5, 20);
  for (const bool per_kernel : {false, true}) {
    WidthTuner::Options tuning = PolicyValue();
    tuning.per_kernel = per_kernel;
    const TunedTrialResult a =
        RunTunedTrial(s.method, tuning, s.maze, s.samples, s.exact, 0.9, 1, 2);
    const TunedTrialResult b =
        RunTunedTrial(s.method, tuning, s.maze, s.samples, s.exact, 0.9, 1, 2);
    EXPECT_EQ(a.sigmas, b.sigmas);
    EXPECT_EQ(a.scan, b.scan);
    EXPECT_EQ(a.refined_sigmas, b.refined_sigmas);
    EXPECT_EQ(a.trial.lspi.weights, b.trial.lspi.weights);
  }
  // WidthTuner itself (Ceres) does not take policy-value, nor refines by it.
  EXPECT_THROW(WidthTuner{PolicyValue()}, InvalidArgument);
  WidthTuner::Options refine_by_itself = PolicyValue();
  refine_by_itself.per_kernel = true;
  refine_by_itself.refine_objective = WidthObjective::kPolicyValue;
  EXPECT_THROW(RunTunedTrial(s.method, refine_by_itself, s.maze, s.samples, s.exact, 0.9, 1, 2),
               InvalidArgument);
}

// LSPI with one width per kernel, rebuilt here from the public pieces the trial runner uses.
TrialResult LearnWithWidths(const MethodSpec& method, const GridWorld& maze,
                            const SampleSet& samples, const ExactSolution& exact,
                            const std::vector<double>& widths, std::uint64_t seed,
                            std::uint64_t trial) {
  const Graph graph = BuildSampleGraph(samples, maze, method.graph);
  Rng rng = Rng::ForStream(seed, trial, StreamPurpose::kCenters);
  CenterOptions centers = method.basis.centers;
  centers.num_centers = method.basis.num_features;
  const std::vector<StateId> chosen = SelectCenters(centers, maze, graph, rng);
  const Eigen::MatrixXd distances = GeodesicDistances(graph, chosen, method.basis.ggk.distances());
  const EstimatedModel model(samples, maze.num_states(), maze.num_actions());
  auto basis = std::make_shared<GaussianKernelBasis>(BasisType::kGeodesicGaussian, distances,
                                                     widths, chosen);
  const StateActionBasis features(basis, maze.num_actions(), method.extension, &model);
  return LearnAndScore(method, features, maze, samples, exact, 0.9);
}

// policy-value with per-kernel widths: Ceres refines the searched width, and the refinement is
// kept exactly when its greedy policy's estimated value is at least the searched width's. With
// every (s, a) sampled the estimate is the true value (a dense solve), so keeping it never makes
// the policy worse.
TEST(PolicyValueTuning, PerKernelRefinementIsKeptOnlyWhenItsPolicyScoresAtLeastAsWell) {
  struct Case {
    std::string name;
    bool full_coverage;
    int kernels;
  };
  int kept = 0;
  for (const Case& c : {Case{"sutton", false, 10}, Case{"three_room", false, 20},
                        Case{"sutton", true, 10}, Case{"three_room", true, 10}}) {
    SCOPED_TRACE(c.name + (c.full_coverage ? " full coverage" : " walks"));
    TuningCase s = Make(c.name, 3, c.kernels);
    if (c.full_coverage) s.samples = testing::FullCoverage(s.maze, 2);
    WidthTuner::Options tuning = PolicyValue();
    tuning.per_kernel = true;
    const TunedTrialResult r =
        RunTunedTrial(s.method, tuning, s.maze, s.samples, s.exact, 0.9, 7, 0);
    WidthTuner::Options global = PolicyValue();
    const TunedTrialResult g =
        RunTunedTrial(s.method, global, s.maze, s.samples, s.exact, 0.9, 7, 0);
    // The search is the global one; then one more LSPI run.
    EXPECT_EQ(r.scan, g.scan);
    EXPECT_EQ(r.evaluations, g.evaluations + 1);
    ASSERT_EQ(r.refined_sigmas.size(), static_cast<std::size_t>(c.kernels));
    for (const double w : r.refined_sigmas) {
      EXPECT_GE(w, tuning.min_sigma);
      EXPECT_LE(w, tuning.max_sigma);
    }
    // The refined score is the estimated value of LSPI's greedy policy at the refined widths.
    const TrialResult refined =
        LearnWithWidths(s.method, s.maze, s.samples, s.exact, r.refined_sigmas, 7, 0);
    const MergedTransitions merged = MergedTransitions::Of(s.samples);
    EXPECT_EQ(EstimatedPolicyValue::Of(merged, s.maze.num_states(), refined.lspi.policy, 0.9).mean,
              r.refined_score);
    EXPECT_EQ(r.refined, r.refined_score >= g.objective_after);
    if (r.refined) {
      ++kept;
      EXPECT_EQ(r.sigmas, r.refined_sigmas);
      EXPECT_EQ(r.objective_after, r.refined_score);
      EXPECT_EQ(r.trial.lspi.weights, refined.lspi.weights);
    } else {
      EXPECT_EQ(r.sigmas, g.sigmas);
      EXPECT_EQ(r.objective_after, g.objective_after);
      EXPECT_EQ(r.trial.lspi.weights, g.trial.lspi.weights);
    }
    if (c.full_coverage) {
      const auto true_mean = [&](const std::vector<ActionId>& policy) {
        const Eigen::VectorXd v = testing::TruePolicyValue(s.maze, policy, 0.9);
        double sum = 0.0;
        int states = 0;
        for (StateId x = 0; x < s.maze.num_states(); ++x) {
          if (s.maze.IsGoal(x)) continue;
          sum += v[x];
          ++states;
        }
        return sum / states;
      };
      EXPECT_NEAR(r.refined_score, true_mean(refined.lspi.policy), 1e-8);
      EXPECT_GE(true_mean(r.trial.lspi.policy), true_mean(g.trial.lspi.policy) - 1e-8);
    }
  }
  RecordProperty("refinements_kept", kept);
}

}  // namespace
}  // namespace ggk
