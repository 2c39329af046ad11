#pragma once
/// \file
/// The transitions behind each edge of a sample graph, and how far apart its ends are without
/// it: the diagnostics of `ggk graph --diagnose` and the inputs of the robust constructions
/// (graph_method.h; issue 34, the paper's section 7).

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/sample_set.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// One undirected edge u - v (u < v) of the naive sample graph.
struct EdgeSupport {
  NodeId u = 0;
  NodeId v = 0;
  /// Transitions u -> v and v -> u among the samples.
  int count_uv = 0;
  int count_vu = 0;
  /// The larger of count_uv / out(u) and count_vu / out(v), out(x) counting every sample that
  /// starts in x (self-transitions included): the edge's empirical transition probability.
  double share = 0.0;
  /// The naive graph's weight: 1, or the Euclidean length in moves.
  double weight = 1.0;
  /// The short-cut score: the shortest distance between u and v in the graph without this edge,
  /// over `weight`. +infinity when no such path is shorter than the horizon ScoreShortcuts was
  /// given; NaN when not scored or the weight is 0. A move inside a room scores 3 (the way around
  /// a square), a teleport across a wall scores tens.
  double shortcut_score = std::numeric_limits<double>::quiet_NaN();

  int count() const { return count_uv + count_vu; }
};

/// The edges of the samples' naive graph on `domain`, ascending by (u, v), with their counts,
/// shares and weights (EdgeWeights: unit, or the Euclidean distance of the states' coordinates
/// over Domain::coordinate_unit); self-transitions make no edge.
/// \throws InvalidArgument when a sample does not fit the domain.
std::vector<EdgeSupport> SampleEdges(const SampleSet& samples, const Domain& domain,
                                     bool euclidean);

/// Fills shortcut_score of every edge of `edges` whose count() is below `below_count`, by a
/// Dijkstra search from u in `graph` that skips the arc u -> v and stops at distance
/// horizon x weight. `graph` holds the edges (the naive graph). O(edges scored x the ball of
/// that radius).
void ScoreShortcuts(const Graph& graph, std::span<EdgeSupport> edges, double horizon,
                    int below_count = std::numeric_limits<int>::max());

}  // namespace ggk
