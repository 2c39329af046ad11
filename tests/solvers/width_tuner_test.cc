#include "ggk/solvers/width_tuner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/state_action_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/graph/shortest_path_engine.h"
#include "ggk/solvers/exact_solver.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// A GGK problem on the Sutton maze: shortest-path distances from 6 centers on the sample graph.
struct MazeProblem {
  GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  SampleSet samples;
  Eigen::MatrixXd distances;
  std::vector<StateId> centers;
  ExactSolution exact;
  std::vector<ActionId> policy;
  std::unique_ptr<EstimatedModel> model;

  MazeProblem() {
    Rng rng(8);
    RandomWalkSampler::Options protocol;
    protocol.num_walks = 10;
    protocol.walk_length = 200;
    samples = RandomWalkSampler(protocol).Sample(maze, rng);
    const Graph graph = BuildSampleGraph(samples, maze);
    auto engine = ShortestPathEngine::Create(graph, ShortestPathEngine::Options());
    centers = {maze.goals()[0], 3, 12, 20, 33, 44};
    const DistanceTable table =
        engine->ManyToAll(std::vector<NodeId>(centers.begin(), centers.end()));
    distances.resize(maze.num_states(), 6);
    for (int j = 0; j < 6; ++j) {
      for (StateId s = 0; s < maze.num_states(); ++s) distances(s, j) = table.at(j, s);
    }
    exact = SolveExactly(maze.TrueMdp(0.9), ExactSolverOptions());
    policy = exact.policy;
    model = std::make_unique<EstimatedModel>(samples, maze.num_states(), 4);
  }
  WidthTuner::Problem Problem(ActionExtension extension) const {
    WidthTuner::Problem p;
    p.distances = &distances;
    p.extension = extension;
    p.model = model.get();
    p.samples = &samples;
    p.domain = &maze;
    p.exact = &exact;
    return p;
  }
};

struct GradientCase {
  WidthObjective objective;
  bool per_kernel;
  ActionExtension extension;
};

void PrintTo(const GradientCase& c, std::ostream* os) {
  *os << ToString(c.objective) << (c.per_kernel ? ", per kernel, " : ", global, ")
      << ToString(c.extension);
}

// A test-name-safe spelling: "cv-td" -> "cv_td".
std::string NameOf(WidthObjective objective) {
  std::string name = ToString(objective);
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

// Each component of `gradient` against the central difference of Evaluate (step 1e-5).
void ExpectCentralDifferences(const WidthTuner& tuner, const WidthTuner::Problem& problem,
                              const std::vector<ActionId>& policy, const Eigen::VectorXd& theta,
                              const Eigen::VectorXd& gradient) {
  ASSERT_EQ(gradient.size(), theta.size());
  for (Eigen::Index q = 0; q < theta.size(); ++q) {
    const double h = 1e-5;
    Eigen::VectorXd up = theta, down = theta;
    up[q] += h;
    down[q] -= h;
    const double numeric =
        (tuner.Evaluate(problem, policy, up) - tuner.Evaluate(problem, policy, down)) / (2 * h);
    EXPECT_NEAR(gradient[q], numeric, 1e-5 * std::max(1.0, std::abs(numeric)) + 1e-9)
        << "parameter " << q;
  }
}

class WidthTunerGradient : public ::testing::TestWithParam<GradientCase> {};

TEST_P(WidthTunerGradient, EqualsCentralFiniteDifferences) {
  const GradientCase c = GetParam();
  const MazeProblem maze;
  WidthTuner::Options options;
  options.objective = c.objective;
  options.per_kernel = c.per_kernel;
  const WidthTuner tuner(options);
  const WidthTuner::Problem problem = maze.Problem(c.extension);
  Eigen::VectorXd theta(c.per_kernel ? 6 : 1);
  for (Eigen::Index q = 0; q < theta.size(); ++q)
    theta[q] = std::log(1.5 + 0.7 * static_cast<double>(q));
  Eigen::VectorXd gradient;
  const double value = tuner.Evaluate(problem, maze.policy, theta, &gradient);
  ASSERT_TRUE(std::isfinite(value));
  ASSERT_GT(value, 0.0);
  ASSERT_GT(gradient.cwiseAbs().maxCoeff(), 1e-6);  // a real slope, not a flat spot
  ExpectCentralDifferences(tuner, problem, maze.policy, theta, gradient);
}

INSTANTIATE_TEST_SUITE_P(
    Objectives, WidthTunerGradient,
    ::testing::Values(GradientCase{WidthObjective::kCvTd, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kCvTd, true, ActionExtension::kShift},
                      GradientCase{WidthObjective::kCvTd, true, ActionExtension::kCopy},
                      GradientCase{WidthObjective::kMspbe, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kMspbe, true, ActionExtension::kShift},
                      GradientCase{WidthObjective::kMspbe, false, ActionExtension::kCopy},
                      GradientCase{WidthObjective::kMspbe, true, ActionExtension::kCopy},
                      GradientCase{WidthObjective::kOracleMse, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kOracleMse, true, ActionExtension::kCopy}),
    [](const auto& param_info) {
      return NameOf(param_info.param.objective) +
             (param_info.param.per_kernel ? "_per_kernel_" : "_global_") +
             ToString(param_info.param.extension);
    });

// The shrinkage penalty adds exactly shrinkage * mean(r^2) * sum_j (theta_j - mean)^2, and its
// gradient still matches finite differences.
TEST(WidthTuner, ShrinkageAddsItsPenaltyWithAnExactGradient) {
  const MazeProblem maze;
  const WidthTuner::Problem problem = maze.Problem(ActionExtension::kShift);
  WidthTuner::Options plain;
  plain.per_kernel = true;
  WidthTuner::Options shrunk = plain;
  shrunk.shrinkage = 0.3;
  Eigen::VectorXd theta(6);
  theta << 0.1, 0.5, 1.0, 1.5, 2.0, 2.5;
  double r2 = 0.0;
  for (const Sample& x : maze.samples) r2 += x.r * x.r / static_cast<double>(maze.samples.size());
  ASSERT_GT(r2, 0.0);
  const double penalty = 0.3 * r2 * (theta.array() - theta.mean()).square().sum();
  Eigen::VectorXd gradient;
  const double value = WidthTuner(shrunk).Evaluate(problem, maze.policy, theta, &gradient);
  EXPECT_NEAR(value, WidthTuner(plain).Evaluate(problem, maze.policy, theta) + penalty,
              1e-12 * value);
  ExpectCentralDifferences(WidthTuner(shrunk), problem, maze.policy, theta, gradient);
}

// The sample-based objectives computed the slow way, from their definitions: dense t x k feature
// matrices from StateActionBasis, one LSTD-Q solve per fold on that fold's complement, held-out
// TD errors sample by sample (no merging, no blocks, no fold subtraction).
double ObjectiveFromDefinition(const MazeProblem& maze, const SampleSet& samples,
                               const WidthTuner::Options& options, ActionExtension extension,
                               double sigma) {
  const int m = 4;
  const auto basis = std::make_shared<GaussianKernelBasis>(
      BasisType::kGeodesicGaussian, maze.distances, std::vector<double>(maze.centers.size(), sigma),
      maze.centers);
  const EstimatedModel model(samples, maze.maze.num_states(), m);
  const StateActionBasis features(basis, m, extension, &model);
  const int k = features.num_features();
  const auto t = static_cast<Eigen::Index>(samples.size());
  Eigen::MatrixXd phi(t, k), z(t, k);
  Eigen::VectorXd r(t);
  for (Eigen::Index i = 0; i < t; ++i) {
    const Sample& x = samples[static_cast<std::size_t>(i)];
    phi.row(i) = features.Features(x.s, x.a).transpose();
    z.row(i) = phi.row(i);
    const ActionId next = x.absorbing ? kNoAction : maze.policy[x.s_next];
    if (next != kNoAction) z.row(i) -= 0.9 * features.Features(x.s_next, next).transpose();
    r[i] = x.r;
  }
  const std::vector<int> fold = AssignFolds(samples.size(), options.folds, options.seed);
  double total = 0.0;
  for (int f = 0; f < options.folds; ++f) {
    Eigen::MatrixXd a = options.ridge * Eigen::MatrixXd::Identity(k, k);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < t; ++i) {
      if (fold[static_cast<std::size_t>(i)] == f) continue;
      a += phi.row(i).transpose() * z.row(i);
      b += phi.row(i).transpose() * r[i];
    }
    const Eigen::VectorXd w = a.lu().solve(b);
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(k);
    double held_out = 0.0;
    for (Eigen::Index i = 0; i < t; ++i) {
      if (fold[static_cast<std::size_t>(i)] != f) continue;
      const double delta = r[i] - z.row(i).dot(w);
      total += options.objective == WidthObjective::kCvTd ? delta * delta : 0.0;
      gram += phi.row(i).transpose() * phi.row(i);
      e += phi.row(i).transpose() * delta;
      held_out += 1.0;
    }
    if (options.objective == WidthObjective::kMspbe) {
      gram.diagonal().array() += held_out * options.projection_ridge;
      const Eigen::VectorXd u = gram.lu().solve(e);
      for (Eigen::Index i = 0; i < t; ++i) {
        if (fold[static_cast<std::size_t>(i)] == f) total += std::pow(phi.row(i).dot(u), 2);
      }
    }
  }
  return total / static_cast<double>(t);
}

class WidthTunerDefinition : public ::testing::TestWithParam<GradientCase> {};

TEST_P(WidthTunerDefinition, ObjectiveEqualsItsDenseSampleBySampleDefinition) {
  const GradientCase c = GetParam();
  const MazeProblem maze;
  // Noisy rewards, so identical transitions differ and the merged rows must account for it.
  SampleSet samples;
  Rng rng(3);
  for (Sample x : maze.samples) {
    x.r += 0.1 * (rng.UniformDouble() - 0.5);
    samples.push_back(x);
  }
  const EstimatedModel model(samples, maze.maze.num_states(), 4);
  WidthTuner::Problem problem = maze.Problem(c.extension);
  problem.samples = &samples;
  problem.model = &model;
  WidthTuner::Options options;
  options.objective = c.objective;
  options.folds = 4;
  options.projection_ridge = 1e-3;
  const WidthTuner tuner(options);
  for (const double sigma : {0.8, 3.0, 9.0}) {
    const double fast =
        tuner.Evaluate(problem, maze.policy, Eigen::VectorXd::Constant(1, std::log(sigma)));
    const double slow = ObjectiveFromDefinition(maze, samples, options, c.extension, sigma);
    ASSERT_GT(slow, 1e-6) << "sigma " << sigma;
    EXPECT_NEAR(fast, slow, 1e-8 * slow) << "sigma " << sigma;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Objectives, WidthTunerDefinition,
    ::testing::Values(GradientCase{WidthObjective::kCvTd, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kCvTd, false, ActionExtension::kCopy},
                      GradientCase{WidthObjective::kMspbe, false, ActionExtension::kShift},
                      GradientCase{WidthObjective::kMspbe, false, ActionExtension::kCopy}),
    [](const auto& param_info) {
      return NameOf(param_info.param.objective) + "_" + ToString(param_info.param.extension);
    });

// A corridor whose Q of the "right" policy is exactly w* K(s; sigma* = 3): the rewards are built
// so that the TD errors vanish at sigma* and nowhere else, so the CV-TD minimum is sigma*.
TEST(WidthTuner, FindsTheWidthOfAnExactlyRepresentableValueFunction) {
  const GridWorld corridor = GridWorld::FromString("...............G\n", "corridor");
  const int n = corridor.num_states();
  Eigen::MatrixXd distances(n, 1);
  for (StateId s = 0; s < n; ++s) distances(s, 0) = std::abs(s - 4);
  const double sigma_star = 3.0;
  const auto q = [&](StateId s) {
    return 2.0 * std::exp(-distances(s, 0) * distances(s, 0) / (2 * sigma_star * sigma_star));
  };
  SampleSet samples;
  for (int repeat = 0; repeat < 5; ++repeat) {
    for (StateId s = 0; s + 1 < n; ++s) {
      const bool absorbing = s + 1 == n - 1;
      samples.push_back(
          {s, GridWorld::kRight, q(s) - (absorbing ? 0.0 : 0.9 * q(s + 1)), s + 1, absorbing});
    }
  }
  std::vector<ActionId> policy(n, GridWorld::kRight);
  policy[n - 1] = kNoAction;
  WidthTuner::Problem problem;
  problem.distances = &distances;
  problem.extension = ActionExtension::kCopy;
  problem.samples = &samples;
  problem.domain = &corridor;
  WidthTuner::Options options;
  options.ridge = 0.0;
  WidthTuner::Summary summary;
  const std::vector<double> sigmas = WidthTuner(options).Tune(problem, policy, &summary);
  ASSERT_EQ(sigmas.size(), 1u);
  EXPECT_NEAR(sigmas[0], sigma_star, 1e-4);
  EXPECT_LT(summary.objective_after, 1e-16);
  EXPECT_GT(summary.objective_before, summary.objective_after);
  EXPECT_FALSE(summary.ceres_report.empty());
}

// Full multi-start keeps the best end of the single starts; screening runs only the start with
// the smallest initial objective; a warm start runs exactly from the widths given.
TEST(WidthTuner, MultiStartKeepsTheBestEndAndScreeningRunsTheBestStart) {
  const MazeProblem maze;
  const auto problem = maze.Problem(ActionExtension::kShift);
  WidthTuner::Options options;
  options.max_iterations = 20;
  std::vector<WidthTuner::Summary> single(options.starts.size());
  std::size_t best_end = 0, best_start = 0;
  for (std::size_t i = 0; i < options.starts.size(); ++i) {
    WidthTuner::Options one = options;
    one.starts = {options.starts[i]};
    WidthTuner(one).Tune(problem, maze.policy, &single[i]);
    if (single[i].objective_after < single[best_end].objective_after) best_end = i;
    if (single[i].objective_before < single[best_start].objective_before) best_start = i;
  }
  WidthTuner::Options full = options;
  full.screen_starts = false;
  WidthTuner::Summary all;
  WidthTuner(full).Tune(problem, maze.policy, &all);
  EXPECT_EQ(all.sigmas, single[best_end].sigmas);
  EXPECT_EQ(all.objective_after, single[best_end].objective_after);
  WidthTuner::Summary screened;
  WidthTuner(options).Tune(problem, maze.policy, &screened);
  EXPECT_EQ(screened.sigmas, single[best_start].sigmas);
  EXPECT_EQ(screened.evaluations, single[best_start].evaluations + 3);
  WidthTuner::Summary warm;
  const std::vector<double> from = {options.starts[best_start]};
  WidthTuner(full).Tune(problem, maze.policy, &warm, from);
  EXPECT_EQ(warm.sigmas, single[best_start].sigmas);
}

// Kernels that reach no state give A = 0; without a ridge the derivative through A^-1 is not
// finite anywhere, which must be an error, not a NaN width.
TEST(WidthTuner, RefusesAnObjectiveThatIsNotFinite) {
  const MazeProblem maze;
  const Eigen::MatrixXd unreachable =
      Eigen::MatrixXd::Constant(maze.maze.num_states(), 2, std::numeric_limits<double>::infinity());
  WidthTuner::Problem problem = maze.Problem(ActionExtension::kCopy);
  problem.distances = &unreachable;
  WidthTuner::Options options;
  options.ridge = 0.0;
  const WidthTuner tuner(options);
  Eigen::VectorXd gradient;
  EXPECT_THROW(tuner.Evaluate(problem, maze.policy, Eigen::VectorXd::Zero(1), &gradient),
               NumericalError);
  EXPECT_THAT([&] { tuner.Tune(problem, maze.policy); },
              ::testing::ThrowsMessage<NumericalError>(::testing::HasSubstr("from any start")));
  options.screen_starts = false;
  EXPECT_THROW(WidthTuner(options).Tune(problem, maze.policy), NumericalError);
}

TEST(WidthTuner, IsDeterministicAndRejectsBadOptions) {
  const MazeProblem maze;
  WidthTuner::Options options;
  options.starts = {2.0};
  options.max_iterations = 5;
  const WidthTuner tuner(options);
  const auto problem = maze.Problem(ActionExtension::kShift);
  EXPECT_EQ(tuner.Tune(problem, maze.policy), tuner.Tune(problem, maze.policy));
  WidthTuner::Options bad;
  bad.min_sigma = 0.0;
  EXPECT_THROW(WidthTuner{bad}, InvalidArgument);
  bad = WidthTuner::Options();
  bad.starts = {100.0};
  EXPECT_THAT([&] { WidthTuner{bad}; }, ::testing::ThrowsMessage<InvalidArgument>(
                                            ::testing::HasSubstr("start 100 is outside")));
  bad = WidthTuner::Options();
  bad.folds = 1;
  EXPECT_THROW(WidthTuner{bad}, InvalidArgument);
  EXPECT_THROW(tuner.Evaluate(problem, maze.policy, Eigen::VectorXd::Zero(3)), InvalidArgument);
  EXPECT_THROW(WidthObjectiveFromString("msbe"), InvalidArgument);
  EXPECT_EQ(WidthObjectiveFromString("mspbe"), WidthObjective::kMspbe);
  bad = WidthTuner::Options();
  bad.shrinkage = -1.0;
  EXPECT_THROW(WidthTuner{bad}, InvalidArgument);
  bad.shrinkage = 0.5;
  EXPECT_THAT([&] { WidthTuner{bad}; },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("per-kernel")));
  bad.per_kernel = true;
  EXPECT_NO_THROW(WidthTuner{bad});
  bad = WidthTuner::Options();
  bad.projection_ridge = 0.0;
  EXPECT_THAT([&] { WidthTuner{bad}; },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("projection_ridge")));
  bad = WidthTuner::Options();
  bad.function_tolerance = 2.0;
  EXPECT_THAT([&] { WidthTuner{bad}; }, ::testing::ThrowsMessage<InvalidArgument>(
                                            ::testing::HasSubstr("function_tolerance = 2")));
  const std::vector<double> outside = {50.0};
  EXPECT_THAT(
      [&] { tuner.Tune(problem, maze.policy, nullptr, outside); },
      ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("warm-start width 50")));
  const std::vector<double> three = {2.0, 2.0, 2.0};
  EXPECT_THROW(tuner.Tune(problem, maze.policy, nullptr, three), InvalidArgument);
  std::vector<ActionId> short_policy(3, 0);
  EXPECT_THROW(tuner.Evaluate(problem, short_policy, Eigen::VectorXd::Zero(1)), InvalidArgument);
}

}  // namespace
}  // namespace ggk
