#include "ggk/solvers/continuous_lspi.h"

#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/solvers/exact_solver.h"

namespace ggk {
namespace {

// A deterministic MDP with n states and m actions (random successors and rewards), as the exact
// oracle, and its samples as continuous one-hot states: with one-hot features and every
// (s, a) sampled once, LSTD-Q is exact and LSPI is policy iteration, so it must end at Q*.
TEST(ContinuousLspi, OneHotFeaturesReachTheExactOptimalQ) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const int n = 9;
    const int m = 3;
    const double gamma = 0.8;
    Rng rng(seed);
    std::vector<Mdp::TransitionMatrix> transitions;
    Eigen::MatrixXd reward(n, m);
    ContinuousSampleSet samples(n, m);
    std::vector<int> successor(static_cast<std::size_t>(n * m));
    for (int s = 0; s < n; ++s) {
      for (int a = 0; a < m; ++a) {
        successor[static_cast<std::size_t>(s * m + a)] = static_cast<int>(rng.UniformInt(n));
        reward(s, a) = static_cast<double>(rng.UniformInt(5)) - 2.0;
      }
    }
    for (int a = 0; a < m; ++a) {
      Mdp::TransitionMatrix p(n, n);
      for (int s = 0; s < n; ++s) p.insert(s, successor[static_cast<std::size_t>(s * m + a)]) = 1.0;
      p.makeCompressed();
      transitions.push_back(std::move(p));
    }
    const Mdp mdp(std::move(transitions), reward, std::vector<std::uint8_t>(n * m, 1), gamma);
    const ExactSolution exact = SolveExactly(mdp, ExactSolverOptions());
    Eigen::MatrixXd features = Eigen::MatrixXd::Zero(n * m, n);
    Eigen::MatrixXd next = Eigen::MatrixXd::Zero(n * m, n);
    for (int s = 0; s < n; ++s) {
      for (int a = 0; a < m; ++a) {
        const int t = successor[static_cast<std::size_t>(s * m + a)];
        samples.Add(Eigen::VectorXd::Unit(n, s), a, reward(s, a), Eigen::VectorXd::Unit(n, t),
                    false);
        features(s * m + a, s) = 1.0;
        next(s * m + a, t) = 1.0;
      }
    }
    Lspi::Options options;
    options.max_iterations = 50;
    for (LinearSolverType solver : {LinearSolverType::kDenseQr, LinearSolverType::kSparseLu}) {
      options.lstd.solver = solver;
      Lspi::Summary summary;
      const ContinuousLspi::Result r =
          ContinuousLspi(options).Run(features, next, samples, gamma, &summary);
      EXPECT_EQ(summary.termination, Lspi::Termination::kConverged) << seed;
      const Eigen::MatrixXd q =
          ContinuousLspi::QValues(Eigen::MatrixXd::Identity(n, n), r.weights, m);
      EXPECT_LT((q - exact.q).cwiseAbs().maxCoeff(), 1e-8) << seed << " " << ToString(solver);
    }
    // The sparse path (tile coding's): the same features as sparse rows, every sparse back-end.
    const SparseBasisValues sparse_features = features.sparseView();
    const SparseBasisValues sparse_next = next.sparseView();
    for (LinearSolverType solver :
         {LinearSolverType::kAuto, LinearSolverType::kSparseQr, LinearSolverType::kIterative}) {
      options.lstd.solver = solver;
      Lspi::Summary summary;
      const ContinuousLspi::Result r =
          ContinuousLspi(options).Run(sparse_features, sparse_next, samples, gamma, &summary);
      EXPECT_EQ(summary.termination, Lspi::Termination::kConverged) << seed;
      ASSERT_FALSE(summary.history.empty());
      EXPECT_NE(summary.history.back().lstd.solver, LinearSolverType::kDenseQr);
      const Eigen::MatrixXd q = ContinuousLspi::QValues(
          SparseBasisValues(Eigen::MatrixXd::Identity(n, n).sparseView()), r.weights, m);
      EXPECT_LT((q - exact.q).cwiseAbs().maxCoeff(), 1e-8) << seed << " " << ToString(solver);
    }
  }
}

// A function no sampled state uses (a tile no sample visits, though next states may reach it):
// LSPI runs without it, its weights are 0, and the others are those of the basis without it.
TEST(ContinuousLspi, SparseFunctionsNoStateUsesGetWeightZero) {
  Rng rng(4);
  const int t = 60;
  const int m = 2;
  ContinuousSampleSet samples(1, m);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(t, 5);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(t, 5);
  for (int i = 0; i < t; ++i) {
    const int s = static_cast<int>(rng.UniformInt(4));     // states use functions 0, 1, 3, 4
    const int next = static_cast<int>(rng.UniformInt(5));  // next states reach 2 as well
    const int col = s < 2 ? s : s + 1;
    f(i, col) = 1.0;
    f(i, 4) = 0.5;
    g(i, next) = 1.0;
    samples.Add(Eigen::VectorXd::Constant(1, s), static_cast<ActionId>(i % m), s == 3 ? 1.0 : 0.0,
                Eigen::VectorXd::Constant(1, next), false);
  }
  Lspi::Options options;
  options.lstd.ridge = 1e-6;
  const ContinuousLspi lspi(options);
  const ContinuousLspi::Result full =
      lspi.Run(SparseBasisValues(f.sparseView()), SparseBasisValues(g.sparseView()), samples, 0.9);
  EXPECT_EQ(full.unvisited_features, 1);
  EXPECT_EQ(full.weights[2 * m], 0.0);
  EXPECT_EQ(full.weights[2 * m + 1], 0.0);
  // The oracle: the dense run on the basis without function 2.
  Eigen::MatrixXd f4(t, 4), g4(t, 4);
  f4 << f.leftCols(2), f.rightCols(2);
  g4 << g.leftCols(2), g.rightCols(2);
  const ContinuousLspi::Result reduced = lspi.Run(f4, g4, samples, 0.9);
  for (int j = 0; j < 4; ++j) {
    const int column = j < 2 ? j : j + 1;
    for (int a = 0; a < m; ++a)
      EXPECT_NEAR(full.weights[a + column * m], reduced.weights[a + j * m], 1e-9) << j << a;
  }
  EXPECT_EQ(full.next_policy, reduced.next_policy);
}

TEST(ContinuousLspi, TerminalSamplesDoNotBootstrap) {
  // One state, one action, reward 1, terminal: Q = 1 whatever gamma (no next-state term).
  ContinuousSampleSet samples(1, 1);
  samples.Add(Eigen::VectorXd::Ones(1), 0, 1.0, Eigen::VectorXd::Ones(1), true);
  const Eigen::MatrixXd f = Eigen::MatrixXd::Ones(1, 1);
  const ContinuousLspi::Result r = ContinuousLspi(Lspi::Options()).Run(f, f, samples, 0.9);
  EXPECT_NEAR(r.weights[0], 1.0, 1e-12);
  EXPECT_EQ(r.next_policy[0], kNoAction);
}

TEST(ContinuousLspi, RejectsMismatchedSizes) {
  ContinuousSampleSet samples(1, 2);
  samples.Add(Eigen::VectorXd::Ones(1), 0, 1.0, Eigen::VectorXd::Ones(1), false);
  const ContinuousLspi lspi(Lspi::Options{});
  EXPECT_THROW(lspi.Run(Eigen::MatrixXd::Ones(2, 3), Eigen::MatrixXd::Ones(2, 3), samples, 0.9),
               InvalidArgument);
  EXPECT_THROW(lspi.Run(Eigen::MatrixXd::Ones(1, 3), Eigen::MatrixXd::Ones(1, 2), samples, 0.9),
               InvalidArgument);
  EXPECT_THROW(ContinuousLspi::QValues(Eigen::MatrixXd::Ones(1, 3), Eigen::VectorXd::Ones(5), 2),
               InvalidArgument);
}

}  // namespace
}  // namespace ggk
