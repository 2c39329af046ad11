#pragma once
// Shared helpers for ggk tests: paths to the project's data, the closed-form maze values,
// seeded random MDPs, and a temporary folder.

#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ggk/core/mdp.h"
#include "ggk/core/random.h"
#include "ggk/domains/grid_world.h"
#include "testing/build_paths.h"

namespace ggk::testing {

/// Absolute path of a file in the source tree, e.g. SourcePath("data/mazes/sutton.txt").
inline std::string SourcePath(const std::string& relative) {
  return ggk::testing::SourceDir() + "/" + relative;
}

inline std::string MazePath(const std::string& name) {
  return SourcePath("data/mazes/" + name + ".txt");
}

/// The closed form of REFERENCE.md section 1 (single goal for the continuing convention):
/// absorbing V*(s) = gamma^(d-1), V*(G) = 0; continuing V*(s) = gamma^(d-1) / (1 - gamma^2),
/// V*(G) = gamma / (1 - gamma^2). States that cannot reach a goal have V* = 0.
inline Eigen::VectorXd ClosedFormValues(const GridWorld& maze, double gamma) {
  const auto d = maze.DistanceToGoal();
  Eigen::VectorXd v(maze.num_states());
  const bool absorbing = maze.goal_convention() == GoalConvention::kAbsorbing;
  const double scale = absorbing ? 1.0 : 1.0 / (1.0 - gamma * gamma);
  for (StateId s = 0; s < maze.num_states(); ++s) {
    if (d[s] < 0) {
      v[s] = 0.0;
    } else if (d[s] == 0) {
      v[s] = absorbing ? 0.0 : gamma * scale;
    } else {
      v[s] = std::pow(gamma, d[s] - 1) * scale;
    }
  }
  return v;
}

/// A random MDP: each allowed (s, a) moves to 1..max_branch random successors with random
/// probabilities; about 15% of pairs are disallowed, about 5% of states terminal; rewards in
/// [-1, 1]. Deterministic for a seed.
inline Mdp RandomMdp(std::uint64_t seed, int n, int m, double gamma, int max_branch = 3) {
  Rng rng(seed);
  std::vector<std::vector<Eigen::Triplet<double, std::int32_t>>> entries(m);
  Eigen::MatrixXd reward = Eigen::MatrixXd::Zero(n, m);
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(n) * m, 0);
  for (StateId s = 0; s < n; ++s) {
    if (rng.UniformDouble() < 0.05) continue;  // terminal
    bool any = false;
    for (ActionId a = 0; a < m; ++a) {
      const bool last_chance = (a == m - 1) && !any;
      if (!last_chance && rng.UniformDouble() < 0.15) continue;
      any = true;
      allowed[static_cast<std::size_t>(s) * m + a] = 1;
      reward(s, a) = 2.0 * rng.UniformDouble() - 1.0;
      const int branches = 1 + static_cast<int>(rng.UniformInt(max_branch));
      std::vector<double> weights(branches);
      for (double& w : weights) w = 0.05 + rng.UniformDouble();
      // Distinct successors: summed duplicates could round to a probability above 1.
      std::vector<StateId> successors;
      while (static_cast<int>(successors.size()) < std::min(branches, n)) {
        const auto next = static_cast<StateId>(rng.UniformInt(n));
        if (std::find(successors.begin(), successors.end(), next) == successors.end()) {
          successors.push_back(next);
        }
      }
      double total = 0.0;
      for (std::size_t b = 0; b < successors.size(); ++b) total += weights[b];
      for (std::size_t b = 0; b < successors.size(); ++b) {
        entries[a].emplace_back(s, successors[b], weights[b] / total);
      }
    }
  }
  std::vector<Mdp::TransitionMatrix> transitions;
  for (ActionId a = 0; a < m; ++a) {
    Mdp::TransitionMatrix p(n, n);
    p.setFromTriplets(entries[a].begin(), entries[a].end());
    transitions.push_back(std::move(p));
  }
  return Mdp(std::move(transitions), std::move(reward), std::move(allowed), gamma);
}

/// A fresh empty folder under the system temporary folder, removed by the destructor.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("ggk_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() { std::filesystem::remove_all(path_); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` to a file in the folder and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(File(name), std::ios::binary) << text;
    return File(name);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace ggk::testing
