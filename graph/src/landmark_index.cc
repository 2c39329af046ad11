#include "ggk/graph/landmark_index.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dijkstra_queries.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"

namespace ggk {
namespace internal {

void ShortestPathTree(const Graph& graph, NodeId root, std::vector<double>& dist,
                      std::vector<NodeId>& parent, std::vector<NodeId>& order) {
  const NodeId n = graph.num_nodes();
  dist.assign(n, kInf);
  parent.assign(n, kNoNode);
  order.clear();
  BinaryHeap heap(n);
  dist[root] = 0.0;
  heap.Push(root, 0.0);
  while (!heap.empty()) {
    const NodeId u = heap.Pop();
    order.push_back(u);
    const auto heads = graph.Neighbors(u);
    const auto weights = graph.Weights(u);
    for (std::size_t k = 0; k < heads.size(); ++k) {
      const NodeId w = heads[k];
      const double nd = dist[u] + weights[k];
      if (nd < dist[w]) {
        if (dist[w] == kInf) {
          heap.Push(w, nd);
        } else {
          heap.DecreaseKey(w, nd);
        }
        dist[w] = nd;
        parent[w] = u;
      }
    }
  }
}

}  // namespace internal

std::string ToString(LandmarkStrategy strategy) {
  return EnumToString(kLandmarkStrategyNames, strategy);
}

LandmarkStrategy LandmarkStrategyFromString(std::string_view text) {
  return EnumFromString(kLandmarkStrategyNames, text, "landmark strategy");
}

void LandmarkIndex::Options::Validate() const {
  if (num_landmarks < 1 || num_landmarks > 64) {
    throw InvalidArgument(
        fmt::format("LandmarkIndex: num_landmarks = {} must be in [1, 64] (16 to 20 is typical)",
                    num_landmarks));
  }
}

double LandmarkIndex::LowerBound(NodeId v, NodeId t) const {
  double bound = 0.0;
  const std::vector<double>& to = symmetric_ ? from_ : to_;
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    const double* f = from_.data() + i * num_nodes_;
    const double* b = to.data() + i * num_nodes_;
    // d(L,v) + d(v,t) >= d(L,t)  =>  d(v,t) >= d(L,t) - d(L,v).
    if (f[v] < internal::kInf) {
      if (f[t] == internal::kInf) return internal::kInf;  // L reaches v but not t: so v cannot
      bound = std::max(bound, f[t] - f[v]);
    }
    // d(v,t) + d(t,L) >= d(v,L)  =>  d(v,t) >= d(v,L) - d(t,L).
    if (b[t] < internal::kInf) {
      if (b[v] == internal::kInf)
        return internal::kInf;  // t reaches L but v does not: so v cannot reach t
      bound = std::max(bound, b[v] - b[t]);
    }
  }
  return bound;
}

LandmarkIndex LandmarkIndex::Build(const Graph& graph, const Options& options) {
  options.Validate();
  LandmarkIndex index;
  const NodeId n = graph.num_nodes();
  index.num_nodes_ = n;
  if (n == 0) return index;
  const Graph reversed = graph.Reversed();
  index.symmetric_ = reversed == graph;
  const std::size_t count = std::min<std::size_t>(options.num_landmarks, n);
  Rng rng = Rng::ForStream(options.seed, 0, StreamPurpose::kLandmarks);
  internal::HeapQuery<BinaryHeap> forward(graph);
  internal::HeapQuery<BinaryHeap> backward(reversed);
  std::vector<std::uint8_t> is_landmark(n, 0);

  const auto add = [&](NodeId landmark) {
    is_landmark[landmark] = 1;
    index.landmarks_.push_back(landmark);
    index.from_.resize(index.landmarks_.size() * n);
    forward.OneToAll(landmark, {index.from_.data() + (index.landmarks_.size() - 1) * n, n});
    if (!index.symmetric_) {
      index.to_.resize(index.landmarks_.size() * n);
      backward.OneToAll(landmark, {index.to_.data() + (index.landmarks_.size() - 1) * n, n});
    }
  };
  // The node maximising the smallest distance from the chosen landmarks (or from `root` when
  // none is chosen); unreachable counts as infinitely far, ties go to the lowest id.
  const auto farthest = [&](const std::vector<double>& root_dist) {
    NodeId best = kNoNode;
    double best_value = -1.0;
    for (NodeId v = 0; v < n; ++v) {
      if (is_landmark[v]) continue;
      double value = index.landmarks_.empty() ? root_dist[v] : internal::kInf;
      for (std::size_t i = 0; i < index.landmarks_.size(); ++i) {
        value = std::min(value, index.from_[i * n + v]);
      }
      if (value > best_value) {
        best_value = value;
        best = v;
      }
    }
    return best;
  };

  if (options.strategy == LandmarkStrategy::kRandom) {
    std::vector<NodeId> ids(n);
    for (NodeId v = 0; v < n; ++v) ids[v] = v;
    for (std::size_t i = 0; i < count; ++i) {
      std::swap(ids[i], ids[i + rng.UniformInt(n - i)]);
      add(ids[i]);
    }
    return index;
  }

  std::vector<double> dist;
  std::vector<NodeId> parent;
  std::vector<NodeId> order;
  const NodeId root = static_cast<NodeId>(rng.UniformInt(n));
  internal::ShortestPathTree(graph, root, dist, parent, order);
  // Farthest from a random root: for kFarthest's first landmark, and kAvoid's seed landmark.
  {
    NodeId first = root;
    for (NodeId v : order) {
      if (dist[v] > dist[first]) first = v;
    }
    add(first);
  }
  std::vector<double> weight(n);
  std::vector<double> size(n);
  std::vector<std::uint8_t> has_landmark(n);
  while (index.landmarks_.size() < count) {
    if (options.strategy == LandmarkStrategy::kFarthest) {
      add(farthest(dist));
      continue;
    }
    // Avoid: a tree from a fresh random root; weight(v) = d(r,v) - lower bound of d(r,v).
    const NodeId r = static_cast<NodeId>(rng.UniformInt(n));
    internal::ShortestPathTree(graph, r, dist, parent, order);
    std::fill(size.begin(), size.end(), 0.0);
    std::fill(has_landmark.begin(), has_landmark.end(), 0);
    for (NodeId v : order) weight[v] = dist[v] - index.LowerBound(r, v);
    // Children are settled after their parents: a reverse sweep accumulates subtree sizes.
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const NodeId v = *it;
      if (is_landmark[v]) has_landmark[v] = 1;
      if (!has_landmark[v]) size[v] += std::max(0.0, weight[v]);
      if (parent[v] != kNoNode) {
        if (has_landmark[v]) {
          has_landmark[parent[v]] = 1;
        } else {
          size[parent[v]] += size[v];
        }
      }
    }
    NodeId w = kNoNode;
    for (NodeId v : order) {
      if (!has_landmark[v] && size[v] > 0.0 && (w == kNoNode || size[v] > size[w])) w = v;
    }
    if (w == kNoNode) {
      add(farthest(dist));  // every subtree is covered: fall back to the farthest node
      continue;
    }
    // Descend to a leaf, always into the heaviest child (children of a landmark-free node are
    // landmark-free).
    while (true) {
      NodeId next = kNoNode;
      for (NodeId c : graph.Neighbors(w)) {
        if (parent[c] == w && (next == kNoNode || size[c] > size[next])) next = c;
      }
      if (next == kNoNode) break;
      w = next;
    }
    add(w);
  }
  return index;
}

}  // namespace ggk
