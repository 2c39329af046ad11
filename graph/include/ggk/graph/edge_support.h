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
  /// The short-cut score: the shortest distance between u and v in the naive graph without this
  /// edge, over `weight` (ShortcutScores). A move inside a room scores 3 (the way around a
  /// square), a lone teleport across a wall scores tens; but many teleports mask each other (the
  /// way around one uses another), which supported_score does not suffer from.
  double shortcut_score = std::numeric_limits<double>::quiet_NaN();
  /// The same distance in the graph of the well-supported edges only (at least
  /// kSupportedCount transitions), over `weight`: what prune:R:K uses, with K for that count.
  double supported_score = std::numeric_limits<double>::quiet_NaN();

  int count() const { return count_uv + count_vu; }
};

/// The edges of the samples' naive graph on `domain`, ascending by (u, v), with their counts,
/// shares and weights (EdgeWeights: unit, or the Euclidean distance of the states' coordinates
/// over Domain::coordinate_unit); self-transitions make no edge.
/// \throws InvalidArgument when a sample does not fit the domain.
std::vector<EdgeSupport> SampleEdges(const SampleSet& samples, const Domain& domain,
                                     bool euclidean);

/// The support under which ggk graph --diagnose calls an edge rare, and the trusted graph of
/// supported_score: edges of at least this many transitions.
inline constexpr int kSupportedCount = 3;

/// For every edge of `edges` whose count() is below `below_count` (NaN for the others): the
/// distance from u to v in `graph` without the arc u -> v, over the edge's weight, by a
/// Dijkstra search that stops at distance horizon x weight (+infinity beyond it; NaN for a
/// weight of 0). `graph` is the naive graph (shortcut_score) or its well-supported edges
/// (supported_score). O(edges scored x the ball of that radius).
std::vector<double> ShortcutScores(const Graph& graph, std::span<const EdgeSupport> edges,
                                   double horizon,
                                   int below_count = std::numeric_limits<int>::max());

/// The graph on `num_nodes` nodes of the edges with at least `min_count` transitions (all edges
/// for 0), undirected, with their weights.
Graph EdgeGraph(NodeId num_nodes, std::span<const EdgeSupport> edges, int min_count = 0);

}  // namespace ggk
