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
#include "testing/dense_copy_basis.h"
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
  for (LinearSolverType solver :
       {LinearSolverType::kAuto, LinearSolverType::kDenseQr, LinearSolverType::kDenseLu,
        LinearSolverType::kSparseLu, LinearSolverType::kSparseQr, LinearSolverType::kIterative}) {
    LstdQ::Options options;
    options.solver = solver;
    LstdQ::Summary summary;
    // TabularBasis is sparse: these are the sparse assembly and, for the dense back-ends, its
    // densified A.
    ASSERT_TRUE(phi.sparse);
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

// Oracle: pinv(A) b from a full SVD, singular values below 1e-10 treated as 0.
Eigen::VectorXd PseudoInverseSolution(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::VectorXd inverse = svd.singularValues();
  for (Eigen::Index i = 0; i < inverse.size(); ++i)
    inverse[i] = inverse[i] > 1e-10 ? 1.0 / inverse[i] : 0.0;
  return svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose() * b;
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
  const Eigen::VectorXd expected = PseudoInverseSolution(a, b);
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

// The policy that takes the last allowed action everywhere.
std::vector<ActionId> LastAllowed(const GridWorld& maze) {
  std::vector<ActionId> policy(maze.num_states());
  for (StateId s = 0; s < maze.num_states(); ++s) {
    const auto allowed = maze.AllowedActions(s);
    policy[s] = allowed.empty() ? kNoAction : allowed.back();
  }
  return policy;
}

// Sparse assembly (compact-support GGK, both extensions, both forms, with counts and with the
// fixed terms) equals the dense block assembly of a dense copy of the same basis.
TEST(SparseLstdQ, AssemblyEqualsTheDenseAssemblyOfTheSameValues) {
  const Problem problem(8);
  const Graph graph = BuildSampleGraph(problem.samples, problem.maze);
  GeodesicGaussianBasis::Options options;
  options.sigma = 3.0;
  options.support = 2.0;
  auto sparse = std::make_shared<GeodesicGaussianBasis>(
      graph, std::vector<StateId>{0, 8, 20, 30, 46}, options);
  auto dense = std::make_shared<testing::DenseCopyBasis>(*sparse);
  const EstimatedModel model(problem.samples, problem.maze.num_states(), 4);
  const std::vector<ActionId> policy = LastAllowed(problem.maze);
  Eigen::VectorXd counts(problem.rewards.size());
  for (Eigen::Index i = 0; i < counts.size(); ++i) counts[i] = 1.0 + static_cast<double>(i % 3);
  for (ActionExtension extension : {ActionExtension::kCopy, ActionExtension::kShift}) {
    const StateActionBasis fs(sparse, 4, extension, &model);
    const StateActionBasis fd(dense, 4, extension, &model);
    const BlockFeatures phi_s = fs.Assemble(problem.states, problem.actions);
    const BlockFeatures next_s = fs.Assemble(problem.next_states, problem.NextActions(policy));
    const BlockFeatures phi_d = fd.Assemble(problem.states, problem.actions);
    const BlockFeatures next_d = fd.Assemble(problem.next_states, problem.NextActions(policy));
    ASSERT_TRUE(phi_s.sparse && !phi_d.sparse);
    const LstdQFixedTerms fixed = PrepareLstdQ(phi_s, problem.rewards, &counts);
    for (LstdForm form : {LstdForm::kFixedPoint, LstdForm::kBellmanResidual}) {
      Eigen::SparseMatrix<double> a_s, a_fixed;
      Eigen::MatrixXd a_d;
      Eigen::VectorXd b_s, b_fixed, b_d;
      AssembleSparseLstdQ(phi_s, next_s, problem.rewards, 0.9, form, &a_s, &b_s, &counts);
      AssembleSparseLstdQ(phi_s, next_s, problem.rewards, 0.9, form, &a_fixed, &b_fixed, &counts,
                          &fixed);
      AssembleLstdQ(phi_d, next_d, problem.rewards, 0.9, form, &a_d, &b_d, &counts);
      const double scale = a_d.cwiseAbs().maxCoeff();
      EXPECT_LT((Eigen::MatrixXd(a_s) - a_d).cwiseAbs().maxCoeff(), 1e-12 * scale)
          << ToString(form);
      EXPECT_EQ(Eigen::MatrixXd(a_fixed), Eigen::MatrixXd(a_s)) << ToString(form);
      EXPECT_LT((b_s - b_d).cwiseAbs().maxCoeff(), 1e-12) << ToString(form);
      EXPECT_EQ(b_fixed, b_s);
      EXPECT_LT(a_s.nonZeros(), a_d.size());
    }
  }
}

// Few samples leave many (s, a) pairs unsampled: A has empty rows, and the sparse back-ends must
// still return the dense COD's minimum-norm weights (on a dense copy of the tabular basis).
TEST(SparseLstdQ, UnsampledPairsGiveTheDenseMinimumNormWeights) {
  const Problem problem(2);
  const int n = problem.maze.num_states();
  auto sparse = std::make_shared<TabularBasis>(n);
  auto dense = std::make_shared<testing::DenseCopyBasis>(*sparse);
  const StateActionBasis fs(sparse, 4, ActionExtension::kCopy);
  const StateActionBasis fd(dense, 4, ActionExtension::kCopy);
  const std::vector<ActionId> policy = LastAllowed(problem.maze);
  const BlockFeatures phi_s = fs.Assemble(problem.states, problem.actions);
  const BlockFeatures next_s = fs.Assemble(problem.next_states, problem.NextActions(policy));
  const BlockFeatures phi_d = fd.Assemble(problem.states, problem.actions);
  const BlockFeatures next_d = fd.Assemble(problem.next_states, problem.NextActions(policy));
  LstdQ::Options dense_options;
  dense_options.solver = LinearSolverType::kDenseQr;
  LstdQ::Summary reference;
  const Eigen::VectorXd expected =
      LstdQ(dense_options).Solve(phi_d, next_d, problem.rewards, 0.9, &reference);
  ASSERT_GT(reference.unsampled_features, 0);
  ASSERT_TRUE(reference.fallback_used);
  for (LinearSolverType solver :
       {LinearSolverType::kAuto, LinearSolverType::kSparseLu, LinearSolverType::kSparseQr}) {
    LstdQ::Options options;
    options.solver = solver;
    LstdQ::Summary summary;
    const Eigen::VectorXd w = LstdQ(options).Solve(phi_s, next_s, problem.rewards, 0.9, &summary);
    EXPECT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-9) << ToString(solver);
    EXPECT_EQ(summary.unsampled_features, reference.unsampled_features);
    EXPECT_EQ(summary.rank, reference.rank) << ToString(solver);
    EXPECT_TRUE(summary.fallback_used) << ToString(solver);
    EXPECT_THAT(summary.fallback_reason, ::testing::HasSubstr("never sampled"));
    EXPECT_EQ(summary.solver,
              solver == LinearSolverType::kAuto ? LinearSolverType::kSparseQr : solver);
    EXPECT_TRUE(std::isinf(summary.condition_estimate));
  }
  // BiCGSTAB pins the unsampled features to 0 and says so: the pinned system is solved.
  LstdQ::Options options;
  options.solver = LinearSolverType::kIterative;
  LstdQ::Summary summary;
  const Eigen::VectorXd w = LstdQ(options).Solve(phi_s, next_s, problem.rewards, 0.9, &summary);
  EXPECT_THAT(summary.fallback_reason, ::testing::HasSubstr("pinned to 0"));
  Eigen::SparseMatrix<double> a;
  Eigen::VectorXd b;
  AssembleSparseLstdQ(phi_s, next_s, problem.rewards, 0.9, LstdForm::kFixedPoint, &a, &b);
  EXPECT_LT((a * w - b).norm(), 1e-9 * std::max(1.0, b.norm()));
  const Eigen::MatrixXd dense_a(a);
  int zeros = 0;
  for (int j = 0; j < a.rows(); ++j) zeros += dense_a.row(j).isZero(0.0) && w[j] == 0.0 ? 1 : 0;
  EXPECT_EQ(zeros, summary.unsampled_features);
}

// An under-determined system whose minimum-norm solution is non-zero on the empty rows' features:
// SPQR's minimum 2-norm solution equals the SVD pseudo-inverse one.
TEST(SparseLstdQ, EmptyRowsGiveThePseudoInverseSolution) {
  Rng rng(12);
  const int k = 30;
  std::vector<Eigen::Triplet<double>> entries;
  for (int r = 0; r < k; ++r) {
    if (r % 4 == 3) continue;  // empty rows
    entries.emplace_back(r, r, 2.0 + rng.UniformDouble());
    for (int e = 0; e < 3; ++e)
      entries.emplace_back(r, static_cast<int>(rng.UniformInt(k)), rng.UniformDouble() - 0.5);
  }
  Eigen::SparseMatrix<double> a(k, k);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::MatrixXd dense(a);
  Eigen::VectorXd b = dense * Eigen::VectorXd::LinSpaced(k, -1.0, 1.0);
  const Eigen::VectorXd expected = PseudoInverseSolution(dense, b);
  for (LinearSolverType solver : {LinearSolverType::kAuto, LinearSolverType::kSparseQr,
                                  LinearSolverType::kSparseLu, LinearSolverType::kDenseQr}) {
    LstdQ::Options options;
    options.solver = solver;
    LstdQ::Summary summary;
    const Eigen::VectorXd w = LstdQ(options).SolveSparseSystem(a, b, &summary);
    EXPECT_LT((w - expected).norm(), 1e-9) << ToString(solver);
    EXPECT_EQ(summary.unsampled_features, k / 4 + (k % 4 == 3 ? 1 : 0)) << ToString(solver);
  }
}

// When the features never sampled have empty columns too, they do not touch A w: their
// minimum-norm weights are 0 and the rest is a square system, which auto gives to UMFPACK.
TEST(SparseLstdQ, IsolatedFeaturesLeaveASquareSystem) {
  Rng rng(13);
  const int k = 24;
  std::vector<Eigen::Triplet<double>> entries;
  const auto isolated = [](int r) { return r % 5 == 2; };
  for (int r = 0; r < k; ++r) {
    if (isolated(r)) continue;
    entries.emplace_back(r, r, 3.0 + rng.UniformDouble());
    for (int e = 0; e < 3; ++e) {
      const int c = static_cast<int>(rng.UniformInt(k));
      if (!isolated(c)) entries.emplace_back(r, c, rng.UniformDouble() - 0.5);
    }
  }
  Eigen::SparseMatrix<double> a(k, k);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::VectorXd b = Eigen::MatrixXd(a) * Eigen::VectorXd::LinSpaced(k, 1.0, 2.0);
  const Eigen::VectorXd expected = PseudoInverseSolution(Eigen::MatrixXd(a), b);
  for (LinearSolverType solver :
       {LinearSolverType::kAuto, LinearSolverType::kSparseLu, LinearSolverType::kSparseQr}) {
    LstdQ::Options options;
    options.solver = solver;
    LstdQ::Summary summary;
    const Eigen::VectorXd w = LstdQ(options).SolveSparseSystem(a, b, &summary);
    EXPECT_LT((w - expected).norm(), 1e-10) << ToString(solver);
    EXPECT_EQ(summary.unsampled_features, 5) << ToString(solver);
    EXPECT_EQ(summary.rank, k - 5) << ToString(solver);
    EXPECT_TRUE(summary.fallback_used) << ToString(solver);
    if (solver != LinearSolverType::kSparseQr) {
      EXPECT_EQ(summary.solver, LinearSolverType::kSparseLu);
      EXPECT_THAT(summary.fallback_reason, ::testing::HasSubstr("minimum-norm weights are 0"));
    }
    for (int r = 0; r < k; ++r) {
      if (isolated(r)) {
        EXPECT_EQ(w[r], 0.0) << ToString(solver);
      }
    }
  }
}

TEST(SparseLstdQ, AutoPicksByLayoutCoverageAndSize) {
  const int k = 50;
  Eigen::SparseMatrix<double> a(k, k);
  a.setIdentity();
  a *= 2.0;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k, 1.0, 2.0);
  LstdQ::Summary summary;
  EXPECT_EQ(LstdQ(LstdQ::Options()).SolveSparseSystem(a, b, &summary), b / 2.0);
  EXPECT_EQ(summary.solver, LinearSolverType::kSparseLu);
  EXPECT_EQ(summary.nnz, k);
  EXPECT_NEAR(summary.condition_estimate, 1.0, 1e-12);
  LstdQ::Options small;
  small.iterative_features = 10;
  const Eigen::VectorXd w = LstdQ(small).SolveSparseSystem(a, b, &summary);
  EXPECT_EQ(summary.solver, LinearSolverType::kIterative);
  EXPECT_LT((w - b / 2.0).norm(), 1e-12);
  EXPECT_LT(summary.solver_residual, 1e-12);
  EXPECT_EQ(summary.condition_estimate, -1.0);
  LstdQ::Summary dense;
  LstdQ(LstdQ::Options()).SolveSystem(Eigen::MatrixXd(a), b, &dense);
  EXPECT_EQ(dense.solver, LinearSolverType::kDenseQr);
}

TEST(SparseLstdQ, DenseBackEndsRefuseSystemsTooLargeToDensify) {
  const int k = kMaxDenseFeatures + 1;
  Eigen::SparseMatrix<double> a(k, k);
  a.setIdentity();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(k);
  for (LinearSolverType solver : {LinearSolverType::kDenseQr, LinearSolverType::kDenseLu}) {
    LstdQ::Options options;
    options.solver = solver;
    try {
      LstdQ(options).SolveSparseSystem(a, b, nullptr);
      ADD_FAILURE() << ToString(solver) << " densified a " << k << " x " << k << " system";
    } catch (const InvalidArgument& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("above its limit"));
    }
  }
  LstdQ::Summary summary;
  EXPECT_EQ(LstdQ(LstdQ::Options()).SolveSparseSystem(a, b, &summary), b);
  EXPECT_EQ(summary.solver, LinearSolverType::kSparseLu);
}

TEST(LstdQ, RejectsBadOptions) {
  LstdQ::Options options;
  options.ridge = -1.0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  options.ridge = 0.0;
  options.rank_tolerance = 0.0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  options.rank_tolerance = 1e-10;
  options.iterative_features = 0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  options.iterative_features = 10;
  options.iterative_tolerance = 1.0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  options.iterative_tolerance = 1e-10;
  options.iterative_max_iterations = 0;
  EXPECT_THROW(LstdQ{options}, InvalidArgument);
  EXPECT_THROW(LinearSolverTypeFromString("cholesky"), InvalidArgument);
  EXPECT_THROW(LstdFormFromString("td0"), InvalidArgument);
}

}  // namespace
}  // namespace ggk
