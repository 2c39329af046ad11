#include "ggk/solvers/lstdq.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/tabular_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/solvers/exact_solver.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

struct Problem {
  GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  SampleSet samples;
  Eigen::VectorXd rewards;
  std::vector<StateId> states, next_states;
  std::vector<ActionId> actions;

  explicit Problem(int walks) {
    Rng rng(21);
    RandomWalkSampler::Options protocol;
    protocol.num_walks = walks;
    protocol.walk_length = 300;
    samples = RandomWalkSampler(protocol).Sample(maze, rng);
    rewards.resize(static_cast<Eigen::Index>(samples.size()));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      states.push_back(samples[i].s);
      actions.push_back(samples[i].a);
      next_states.push_back(samples[i].s_next);
      rewards[static_cast<Eigen::Index>(i)] = samples[i].r;
    }
  }
  std::vector<ActionId> NextActions(const std::vector<ActionId>& policy) const {
    std::vector<ActionId> next;
    for (const Sample& x : samples) next.push_back(x.absorbing ? kNoAction : policy[x.s_next]);
    return next;
  }
};

// Oracle: the textbook per-sample sums A = sum phi (phi - g phi')^T, b = sum phi r on dense rows.
void DenseSums(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& next, const Eigen::VectorXd& r,
               double g, LstdForm form, Eigen::MatrixXd* a, Eigen::VectorXd* b) {
  a->setZero(phi.cols(), phi.cols());
  b->setZero(phi.cols());
  for (Eigen::Index i = 0; i < phi.rows(); ++i) {
    const Eigen::VectorXd x = phi.row(i).transpose();
    const Eigen::VectorXd d = x - g * next.row(i).transpose();
    const Eigen::VectorXd& left = form == LstdForm::kFixedPoint ? x : d;
    *a += left * d.transpose();
    *b += left * r[i];
  }
}

TEST(LstdQ, BlockedAssemblyEqualsPerSampleOuterProducts) {
  const Problem problem(5);
  const Graph graph = BuildSampleGraph(problem.samples, problem.maze);
  GeodesicGaussianBasis::Options options;
  options.sigma = 3.0;
  auto basis = std::make_shared<GeodesicGaussianBasis>(
      graph, std::vector<StateId>{0, 8, 20, 30, 46}, options);
  const EstimatedModel model(problem.samples, problem.maze.num_states(), 4);
  const StateActionBasis features(basis, 4, ActionExtension::kShift, &model);
  std::vector<ActionId> policy(problem.maze.num_states());
  for (StateId s = 0; s < problem.maze.num_states(); ++s) {
    const auto allowed = problem.maze.AllowedActions(s);
    policy[s] = allowed.empty() ? kNoAction : allowed.back();
  }
  const BlockFeatures phi = features.Assemble(problem.states, problem.actions);
  const BlockFeatures next = features.Assemble(problem.next_states, problem.NextActions(policy));
  for (LstdForm form : {LstdForm::kFixedPoint, LstdForm::kBellmanResidual}) {
    Eigen::MatrixXd a, a_oracle;
    Eigen::VectorXd b, b_oracle;
    AssembleLstdQ(phi, next, problem.rewards, 0.9, form, &a, &b);
    DenseSums(phi.ToDense(), next.ToDense(), problem.rewards, 0.9, form, &a_oracle, &b_oracle);
    EXPECT_LT((a - a_oracle).cwiseAbs().maxCoeff(), 1e-9 * a_oracle.cwiseAbs().maxCoeff())
        << ToString(form);
    EXPECT_LT((b - b_oracle).cwiseAbs().maxCoeff(), 1e-12) << ToString(form);
  }
}

// With tabular features and every allowed pair sampled, LSTD-Q is exact policy evaluation.
TEST(LstdQ, TabularFeaturesGiveTheExactQOfThePolicy) {
  const Problem problem(40);
  const int n = problem.maze.num_states();
  const EstimatedModel model(problem.samples, n, 4);
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a : problem.maze.AllowedActions(s))
      ASSERT_TRUE(model.is_sampled(s, a)) << s << " " << a;
  }
  const StateActionBasis features(std::make_shared<TabularBasis>(n), 4, ActionExtension::kCopy);
  Rng rng(3);
  std::vector<ActionId> policy(n, kNoAction);
  for (StateId s = 0; s < n; ++s) {
    const auto allowed = problem.maze.AllowedActions(s);
    if (!allowed.empty()) policy[s] = allowed[rng.UniformInt(allowed.size())];
  }
  // Oracle: V^pi from (I - g P_pi) V = R_pi on the true model, then Q = R + g P V.
  const Mdp mdp = problem.maze.TrueMdp(0.9);
  Eigen::MatrixXd system = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r_pi = Eigen::VectorXd::Zero(n);
  for (StateId s = 0; s < n; ++s) {
    if (policy[s] == kNoAction) continue;
    r_pi[s] = mdp.reward(s, policy[s]);
    for (Mdp::TransitionMatrix::InnerIterator it(mdp.transitions(policy[s]), s); it; ++it)
      system(s, it.col()) -= 0.9 * it.value();
  }
  const Eigen::VectorXd v_pi = system.partialPivLu().solve(r_pi);
  const Eigen::MatrixXd q_pi = ComputeQ(mdp, v_pi);
  const BlockFeatures phi = features.Assemble(problem.states, problem.actions);
  const BlockFeatures next = features.Assemble(problem.next_states, problem.NextActions(policy));
  for (LinearSolverType solver : {LinearSolverType::kDenseQr, LinearSolverType::kDenseLu,
                                  LinearSolverType::kSparseLu, LinearSolverType::kSparseQr}) {
    LstdQ::Options options;
    options.solver = solver;
    LstdQ::Summary summary;
    const Eigen::VectorXd w = LstdQ(options).Solve(phi, next, problem.rewards, 0.9, &summary);
    for (StateId s = 0; s < n; ++s) {
      for (ActionId a : problem.maze.AllowedActions(s)) {
        EXPECT_NEAR(w[features.FeatureIndex(a, s)], q_pi(s, a), 1e-9)
            << ToString(solver) << " " << s << " " << a;
      }
    }
    EXPECT_EQ(summary.num_features, 4 * n);
  }
}

TEST(LstdQ, RankDeficientSystemsGiveTheMinimumNormSolutionOnEveryBackEnd) {
  // A singular 6 x 6 system of rank 4 with b in its range: every back-end returns pinv(A) b.
  Rng rng(9);
  Eigen::MatrixXd u(6, 4), v(6, 4);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    u.data()[i] = rng.UniformDouble() - 0.5;
    v.data()[i] = rng.UniformDouble() - 0.5;
  }
  const Eigen::MatrixXd a = u * v.transpose();
  const Eigen::VectorXd b = a * Eigen::VectorXd::Ones(6);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::VectorXd inverse = svd.singularValues();
  for (Eigen::Index i = 0; i < inverse.size(); ++i)
    inverse[i] = inverse[i] > 1e-10 ? 1.0 / inverse[i] : 0.0;
  const Eigen::VectorXd expected =
      svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose() * b;
  for (LinearSolverType solver : {LinearSolverType::kDenseQr, LinearSolverType::kDenseLu,
                                  LinearSolverType::kSparseLu, LinearSolverType::kSparseQr}) {
    LstdQ::Options options;
    options.solver = solver;
    LstdQ::Summary summary;
    const Eigen::VectorXd w = LstdQ(options).SolveSystem(a, b, &summary);
    EXPECT_LT((w - expected).norm(), 1e-8) << ToString(solver);
    EXPECT_TRUE(summary.fallback_used) << ToString(solver);
    EXPECT_EQ(summary.rank, 4) << ToString(solver);
  }
  // Ridge makes it regular: (A + lambda I) w = b exactly.
  LstdQ::Options ridge;
  ridge.ridge = 0.5;
  LstdQ::Summary summary;
  const Eigen::VectorXd w = LstdQ(ridge).SolveSystem(a, b, &summary);
  EXPECT_FALSE(summary.fallback_used);
  EXPECT_LT(((a + 0.5 * Eigen::MatrixXd::Identity(6, 6)) * w - b).norm(), 1e-10);
}

TEST(LstdQ, RejectsBadOptions) {
  LstdQ::Options options;
  options.ridge = -1.0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  options.ridge = 0.0;
  options.rank_tolerance = 0.0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  EXPECT_THROW(LinearSolverTypeFromString("cholesky"), InvalidArgument);
  EXPECT_THROW(LstdFormFromString("td0"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
