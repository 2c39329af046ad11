#pragma once
/// \file
/// ALT landmarks (Goldberg & Harrelson 2005): distances from and to a few landmark nodes give
/// feasible A* potentials.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/enum_names.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// How landmarks are chosen.
/// - kRandom: distinct uniform nodes.
/// - kFarthest: the node farthest from a random root, then repeatedly the node farthest from
///   the landmarks chosen so far (unreachable counts as farthest, so every component gets one).
/// - kAvoid (Goldberg & Werneck 2005): grow a shortest-path tree from a random root, weigh each
///   node by how badly the current landmarks bound its distance from the root, descend from the
///   heaviest landmark-free subtree to a leaf, and take that leaf.
enum class LandmarkStrategy { kRandom, kFarthest, kAvoid };
/// The names of LandmarkStrategy, in the order the command line and configs list them.
inline constexpr std::array<EnumName<LandmarkStrategy>, 3> kLandmarkStrategyNames = {{
    {LandmarkStrategy::kRandom, "random"},
    {LandmarkStrategy::kFarthest, "farthest"},
    {LandmarkStrategy::kAvoid, "avoid"},
}};

std::string ToString(LandmarkStrategy strategy);
/// Parses "random", "farthest" or "avoid".
LandmarkStrategy LandmarkStrategyFromString(std::string_view text);

/// Landmark distances of one graph. Immutable after Build; share it between threads.
class LandmarkIndex {
 public:
  struct Options {
    /// Number of landmarks L, in [1, 64]; capped at the number of nodes.
    int num_landmarks = 16;
    LandmarkStrategy strategy = LandmarkStrategy::kAvoid;
    /// Seed of the random choices (roots, random landmarks).
    std::uint64_t seed = 1;
    void Validate() const;
  };

  LandmarkIndex() = default;
  /// Selects landmarks and stores d(L, v) for every node, and d(v, L) when the graph is directed
  /// (not symmetric). Cost: about L (plus L for kAvoid) Dijkstra runs. The index keeps its own
  /// distance arrays and no reference to `graph`.
  static LandmarkIndex Build(const Graph& graph, const Options& options);

  const std::vector<NodeId>& landmarks() const { return landmarks_; }
  std::size_t num_landmarks() const { return landmarks_.size(); }
  /// d(landmark i, v) and d(v, landmark i); +infinity when unreachable.
  double from(std::size_t i, NodeId v) const { return from_[i * num_nodes_ + v]; }
  double to(std::size_t i, NodeId v) const {
    return (symmetric_ ? from_ : to_)[i * num_nodes_ + v];
  }

  /// Lower bound on d(v, t): max over landmarks of max(d(L,t) - d(L,v), d(v,L) - d(t,L)), shrunk
  /// by a relative 1e-12 so that rounding can never make it exceed the true distance or make a
  /// reduced cost negative. 0 when no landmark gives a finite bound.
  double LowerBound(NodeId v, NodeId t) const;

  std::size_t memory_bytes() const { return (from_.size() + to_.size()) * sizeof(double); }

 private:
  NodeId num_nodes_ = 0;
  bool symmetric_ = true;
  std::vector<NodeId> landmarks_;
  std::vector<double> from_;  // L x n
  std::vector<double> to_;    // L x n, empty when symmetric
};

}  // namespace ggk
