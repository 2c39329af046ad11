// The chain walk of the LSPI paper: its model against a dense Bellman solve and a closed form,
// its sampled steps against the model, its parameter files.

#include "ggk/domains/chain_walk.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/solvers/exact_solver.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// Policy iteration with dense solves of (I - gamma P_pi) v = r_pi: the oracle for V*.
Eigen::VectorXd DenseOptimalValues(const Mdp& mdp) {
  const int n = mdp.num_states();
  std::vector<ActionId> policy(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  for (int round = 0; round < 200; ++round) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd r(n);
    for (StateId s = 0; s < n; ++s) {
      const ActionId pi = policy[static_cast<std::size_t>(s)];
      Eigen::RowVectorXd row = Eigen::MatrixXd(mdp.transitions(pi)).row(s);
      a.row(s) -= mdp.gamma() * row;
      r[s] = mdp.reward(s, pi);
    }
    v = a.partialPivLu().solve(r);
    bool changed = false;
    for (StateId s = 0; s < n; ++s) {
      ActionId best = policy[static_cast<std::size_t>(s)];
      double best_q = -1e300;
      for (ActionId b = 0; b < mdp.num_actions(); ++b) {
        const double q =
            mdp.reward(s, b) + mdp.gamma() * Eigen::MatrixXd(mdp.transitions(b)).row(s).dot(v);
        if (q > best_q + 1e-12) {
          best_q = q;
          best = b;
        }
      }
      if (best != policy[static_cast<std::size_t>(s)]) {
        policy[static_cast<std::size_t>(s)] = best;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return v;
}

TEST(ChainWalk, OptimalValuesMatchADenseBellmanSolve) {
  const ChainWalk chain;
  ASSERT_EQ(chain.num_states(), 50);
  const Mdp mdp = chain.TrueMdp(0.9);
  const ExactSolution exact = SolveExactly(mdp, ExactSolverOptions());
  const Eigen::VectorXd oracle = DenseOptimalValues(mdp);
  EXPECT_LT((exact.v - oracle).cwiseAbs().maxCoeff(), 1e-9);
  // The optimal policy heads for the nearer reward state: right below state 10 (ids 0..8), left
  // just above it, right just below 41, left above it.
  for (StateId s = 0; s < 9; ++s) EXPECT_EQ(exact.policy[s], ChainWalk::kRight) << s;
  for (StateId s = 10; s < 20; ++s) EXPECT_EQ(exact.policy[s], ChainWalk::kLeft) << s;
  for (StateId s = 30; s < 40; ++s) EXPECT_EQ(exact.policy[s], ChainWalk::kRight) << s;
  for (StateId s = 41; s < 50; ++s) EXPECT_EQ(exact.policy[s], ChainWalk::kLeft) << s;
}

TEST(ChainWalk, DeterministicMovesGiveTheContinuingClosedForm) {
  // success = 1: a reward state at distance d >= 1 is entered after d moves and re-entered every
  // two moves, V*(s) = gamma^(d-1) / (1 - gamma^2); on the reward state gamma / (1 - gamma^2).
  ChainWalkOptions options;
  options.length = 12;
  options.success = 1.0;
  options.reward_states = {6};
  const ChainWalk chain(options);
  const double gamma = 0.8;
  const ExactSolution exact = SolveExactly(chain.TrueMdp(gamma), ExactSolverOptions());
  for (StateId s = 0; s < chain.num_states(); ++s) {
    const int d = chain.DistanceToGoal()[s];
    const double expected =
        d == 0 ? gamma / (1.0 - gamma * gamma) : std::pow(gamma, d - 1) / (1.0 - gamma * gamma);
    EXPECT_NEAR(exact.v[s], expected, 1e-10) << s;
  }
}

TEST(ChainWalk, StepsFollowTheModel) {
  const ChainWalk chain;
  Rng rng(7);
  const int trials = 20000;
  int forward = 0;
  for (int k = 0; k < trials; ++k) {
    const Transition t = chain.Step(20, ChainWalk::kRight, rng);
    EXPECT_TRUE(chain.CanProduce(20, ChainWalk::kRight, t));
    if (t.next == 21) ++forward;
  }
  // Binomial(20000, 0.9): standard deviation 42; five of them.
  EXPECT_NEAR(forward, 0.9 * trials, 5 * std::sqrt(trials * 0.9 * 0.1));
  // Off the ends a move stays put; entering a reward state pays 1.
  const Transition stay = chain.Step(0, ChainWalk::kLeft, rng);
  EXPECT_TRUE(stay.next == 0 || stay.next == 1);
  EXPECT_TRUE(chain.CanProduce(8, ChainWalk::kRight, Transition{9, 1.0, false}));
  EXPECT_FALSE(chain.CanProduce(8, ChainWalk::kRight, Transition{9, 0.0, false}));
  EXPECT_FALSE(chain.CanProduce(8, ChainWalk::kRight, Transition{11, 0.0, false}));
  EXPECT_FALSE(chain.CanProduce(8, ChainWalk::kRight, Transition{9, 1.0, true}));
}

TEST(ChainWalk, ParameterFilesAreReadAndBadOnesRefusedWithTheirPosition) {
  const testing::TemporaryFolder folder;
  const ChainWalkOptions read = ChainWalkOptions::FromFile(
      folder.Write("good.json", "{\"length\": 20, \"success\": 0.7, \"reward_states\": [3, 17]}"));
  EXPECT_EQ(read.length, 20);
  EXPECT_EQ(read.success, 0.7);
  EXPECT_EQ(read.reward_states, (std::vector<int>{3, 17}));
  const auto refused = [&](const std::string& text, const std::string& expected) {
    const std::string path = folder.Write("bad.json", text);
    try {
      ChainWalkOptions::FromFile(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("{\"length\": 1}", "bad.json:1:12");
  refused("{\"length\": 2.5}", "integer");
  refused("{\n  \"lenght\": 20}", "bad.json:2:13");
  refused("{\"length\": 10, \"reward_states\": [3, 12]}", "beyond the chain's length 10");
  refused("{\"reward_states\": [5, 5]}", "ascending");
  refused("{\"success\": 1.5}", "success");
}

}  // namespace
}  // namespace ggk
