#include "ggk/graph/edge_support.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>

namespace ggk {

std::vector<EdgeSupport> SampleEdges(const SampleSet& samples, const Domain& domain,
                                     bool euclidean) {
  samples.Validate(domain);
  const auto n = static_cast<std::size_t>(domain.num_states());
  std::vector<int> out(n, 0);
  // Each transition as (smaller end, larger end, direction), sorted so that an edge's
  // transitions are adjacent.
  std::vector<std::uint64_t> keys;
  keys.reserve(samples.size());
  for (const Sample& x : samples) {
    ++out[static_cast<std::size_t>(x.s)];
    if (x.s == x.s_next) continue;
    const auto lo = static_cast<std::uint64_t>(std::min(x.s, x.s_next));
    const auto hi = static_cast<std::uint64_t>(std::max(x.s, x.s_next));
    keys.push_back((lo << 32 | hi) << 1 | (x.s > x.s_next ? 1u : 0u));
  }
  std::sort(keys.begin(), keys.end());
  std::vector<EdgeSupport> edges;
  for (std::size_t i = 0; i < keys.size();) {
    EdgeSupport e;
    e.u = static_cast<NodeId>(keys[i] >> 33);
    e.v = static_cast<NodeId>((keys[i] >> 1) & 0xffffffffu);
    for (; i < keys.size() && (keys[i] >> 1) == ((static_cast<std::uint64_t>(e.u) << 32) | e.v);
         ++i) {
      ((keys[i] & 1u) != 0 ? e.count_vu : e.count_uv) += 1;
    }
    // A goal under the absorbing convention starts no sample (out 0): only the observed
    // directions have a share.
    e.share = std::max(e.count_uv > 0 ? static_cast<double>(e.count_uv) / out[e.u] : 0.0,
                       e.count_vu > 0 ? static_cast<double>(e.count_vu) / out[e.v] : 0.0);
    if (euclidean) {
      e.weight = (domain.Coordinates(static_cast<StateId>(e.u)) -
                  domain.Coordinates(static_cast<StateId>(e.v)))
                     .norm() /
                 domain.coordinate_unit();
    }
    edges.push_back(e);
  }
  return edges;
}

Graph EdgeGraph(NodeId num_nodes, std::span<const EdgeSupport> edges, int min_count) {
  std::vector<Arc> arcs;
  arcs.reserve(edges.size());
  for (const EdgeSupport& e : edges) {
    if (e.count() >= min_count) arcs.push_back({e.u, e.v, e.weight});
  }
  return Graph::Undirected(num_nodes, std::move(arcs));
}

std::vector<double> ShortcutScores(const Graph& graph, std::span<const EdgeSupport> edges,
                                   double horizon, int below_count) {
  std::vector<double> scores(edges.size(), std::numeric_limits<double>::quiet_NaN());
  const auto n = static_cast<std::size_t>(graph.num_nodes());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> distance(n, inf);
  std::vector<NodeId> touched;
  using Entry = std::pair<double, NodeId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const EdgeSupport& e = edges[k];
    if (e.count() >= below_count || !(e.weight > 0.0)) continue;
    const double cutoff = horizon * e.weight;
    double found = inf;
    distance[e.u] = 0.0;
    touched.push_back(e.u);
    heap.push({0.0, e.u});
    while (!heap.empty()) {
      const auto [d, x] = heap.top();
      heap.pop();
      if (d > distance[x]) continue;
      if (x == e.v) {
        found = d;
        break;
      }
      const auto heads = graph.Neighbors(x);
      const auto weights = graph.Weights(x);
      for (std::size_t i = 0; i < heads.size(); ++i) {
        const NodeId y = heads[i];
        if (x == e.u && y == e.v) continue;  // the edge itself
        const double dy = d + weights[i];
        if (dy <= cutoff && dy < distance[y]) {
          if (distance[y] == inf) touched.push_back(y);
          distance[y] = dy;
          heap.push({dy, y});
        }
      }
    }
    scores[k] = found / e.weight;
    for (NodeId x : touched) distance[x] = inf;
    touched.clear();
    heap = {};
  }
  return scores;
}

}  // namespace ggk
