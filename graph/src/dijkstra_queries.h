#pragma once
// Private: the query loops of every engine. Hot loops are templates over the heap; the virtual
// call happens once per query, never per arc.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "ggk/graph/binary_heap.h"
#include "ggk/graph/fibonacci_heap.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/landmark_index.h"
#include "ggk/graph/radix_heap.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk::internal {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The relaxation step every Dijkstra variant shares: for each arc u -> w, the label du + weight;
/// when it is below dist[w], calls improve(w, label), which updates dist and the variant's queue.
/// Counts the arcs as relaxed. A template so that `improve` is inlined into the loop.
template <class Improve>
inline void RelaxArcs(const Graph& graph, NodeId u, double du, const double* dist,
                      QueryStats& stats, const Improve& improve) {
  const auto& offsets = graph.offsets();
  const NodeId* heads = graph.heads().data();
  const double* weights = graph.weights().data();
  const auto end = offsets[u + 1];
  stats.relaxed += end - offsets[u];
  for (auto k = offsets[u]; k < end; ++k) {
    const NodeId w = heads[k];
    const double nd = du + weights[k];
    if (nd < dist[w]) improve(w, nd);
  }
}

/// Dijkstra (or, with landmarks, A*) over an indexed heap with decrease-key.
template <class Heap>
class HeapQuery final : public ShortestPathQuery {
 public:
  explicit HeapQuery(const Graph& graph, const LandmarkIndex* landmarks = nullptr)
      : ShortestPathQuery(graph.num_nodes()),
        graph_(graph),
        landmarks_(landmarks),
        heap_(graph.num_nodes()),
        dist_(graph.num_nodes(), kInf),
        potential_(landmarks != nullptr ? graph.num_nodes() : 0, 0.0) {
    touched_.reserve(1024);
  }

  void RunOneToAll(NodeId source, std::span<double> distances) override {
    std::fill(distances.begin(), distances.end(), kInf);
    distances[source] = 0.0;
    heap_.Push(source, 0.0);
    ++stats_.pushes;
    ++stats_.queries;
    double* dist = distances.data();
    while (!heap_.empty()) {
      const NodeId u = heap_.Pop();
      ++stats_.settled;
      RelaxArcs(graph_, u, dist[u], dist, stats_, [&](NodeId w, double nd) {
        if (dist[w] == kInf) {
          heap_.Push(w, nd);
          ++stats_.pushes;
        } else {
          heap_.DecreaseKey(w, nd);
          ++stats_.decrease_keys;
        }
        dist[w] = nd;
      });
    }
  }

  double RunPointToPoint(NodeId s, NodeId t) override {
    ++stats_.queries;
    const bool astar = landmarks_ != nullptr;
    double result = kInf;
    const auto reach = [&](NodeId v, double d) {
      // First time v gets a label: record it for the reset and compute its potential.
      touched_.push_back(v);
      dist_[v] = d;
      if (astar) potential_[v] = landmarks_->LowerBound(v, t);
    };
    reach(s, 0.0);
    if (!astar || potential_[s] < kInf) {
      heap_.Push(s, astar ? potential_[s] : 0.0);
      ++stats_.pushes;
    }
    while (!heap_.empty()) {
      const NodeId u = heap_.Pop();
      ++stats_.settled;
      if (u == t) {
        result = dist_[t];
        break;
      }
      RelaxArcs(graph_, u, dist_[u], dist_.data(), stats_, [&](NodeId w, double nd) {
        if (dist_[w] == kInf) {
          reach(w, nd);
        } else {
          dist_[w] = nd;
        }
        const double key = astar ? nd + potential_[w] : nd;
        if (key == kInf) return;  // the landmarks prove that t is unreachable from w
        if (heap_.Contains(w)) {
          heap_.DecreaseKey(w, key);
          ++stats_.decrease_keys;
        } else {
          // A new node, or (A* with rounding in the potential only) a re-opened one.
          heap_.Push(w, key);
          ++stats_.pushes;
        }
      });
    }
    heap_.Clear();
    for (NodeId v : touched_) dist_[v] = kInf;
    touched_.clear();
    return result;
  }

 private:
  const Graph& graph_;
  const LandmarkIndex* landmarks_;
  Heap heap_;
  std::vector<double> dist_;
  std::vector<double> potential_;
  std::vector<NodeId> touched_;
};

/// The queue of binary-lazy: a plain binary heap of (key, node) entries (std::push_heap).
class LazyBinaryQueue {
 public:
  bool empty() const { return heap_.empty(); }
  void Clear() { heap_.clear(); }
  void Push(double key, NodeId v) {
    heap_.push_back({key, v});
    std::push_heap(heap_.begin(), heap_.end());
  }
  NodeId Pop() {
    std::pop_heap(heap_.begin(), heap_.end());
    const NodeId v = heap_.back().node;
    heap_.pop_back();
    return v;
  }

 private:
  struct Entry {
    double key;
    NodeId node;
    bool operator<(const Entry& o) const { return key > o.key; }  // min-heap via std::*_heap
  };
  std::vector<Entry> heap_;
};

/// The queue of radix: a radix heap over the labels, which the engine has checked are integers
/// below 2^53 (so the conversion to uint64 is exact).
class RadixQueue {
 public:
  bool empty() const { return heap_.empty(); }
  void Clear() { heap_.Clear(); }
  void Push(double key, NodeId v) { heap_.Push(static_cast<std::uint64_t>(key), v); }
  NodeId Pop() { return heap_.Pop().second; }

 private:
  RadixHeap heap_;
};

/// Dijkstra with lazy deletion over `Queue` (LazyBinaryQueue, RadixQueue): a relaxation pushes a
/// new entry instead of decreasing a key, and entries of settled nodes are skipped when popped.
template <class Queue>
class LazyQuery final : public ShortestPathQuery {
 public:
  explicit LazyQuery(const Graph& graph)
      : ShortestPathQuery(graph.num_nodes()),
        graph_(graph),
        dist_(graph.num_nodes(), kInf),
        settled_(graph.num_nodes(), 0) {}

  void RunOneToAll(NodeId source, std::span<double> distances) override {
    std::fill(distances.begin(), distances.end(), kInf);
    Run(source, kNoNode, distances.data());
    for (NodeId v : touched_) settled_[v] = 0;
    touched_.clear();
  }
  double RunPointToPoint(NodeId s, NodeId t) override {
    const double d = Run(s, t, dist_.data());
    for (NodeId v : touched_) {
      settled_[v] = 0;
      dist_[v] = kInf;
    }
    touched_.clear();
    return d;
  }

 private:
  double Run(NodeId s, NodeId t, double* dist) {
    ++stats_.queries;
    queue_.Clear();
    dist[s] = 0.0;
    touched_.push_back(s);
    queue_.Push(0.0, s);
    ++stats_.pushes;
    while (!queue_.empty()) {
      const NodeId u = queue_.Pop();
      if (settled_[u]) continue;  // stale entry
      settled_[u] = 1;
      ++stats_.settled;
      if (u == t) return dist[t];
      RelaxArcs(graph_, u, dist[u], dist, stats_, [&](NodeId w, double nd) {
        if (dist[w] == kInf) {
          touched_.push_back(w);
        } else {
          ++stats_.decrease_keys;
        }
        dist[w] = nd;
        queue_.Push(nd, w);
        ++stats_.pushes;
      });
    }
    return kInf;
  }

  const Graph& graph_;
  std::vector<double> dist_;
  std::vector<std::uint8_t> settled_;
  Queue queue_;
  std::vector<NodeId> touched_;
};

using LazyHeapQuery = LazyQuery<LazyBinaryQueue>;
using RadixQuery = LazyQuery<RadixQueue>;

/// Dijkstra with an array scan for the minimum: O(n) per settled node, O(n^2) per query.
class NaiveQuery final : public ShortestPathQuery {
 public:
  explicit NaiveQuery(const Graph& graph)
      : ShortestPathQuery(graph.num_nodes()),
        graph_(graph),
        dist_(graph.num_nodes(), kInf),
        settled_(graph.num_nodes(), 0) {}

  void RunOneToAll(NodeId source, std::span<double> distances) override {
    std::fill(distances.begin(), distances.end(), kInf);
    Run(source, kNoNode, distances.data());
  }
  double RunPointToPoint(NodeId s, NodeId t) override {
    std::fill(dist_.begin(), dist_.end(), kInf);
    return Run(s, t, dist_.data());
  }

 private:
  double Run(NodeId s, NodeId t, double* dist) {
    ++stats_.queries;
    const NodeId n = graph_.num_nodes();
    std::fill(settled_.begin(), settled_.end(), 0);
    dist[s] = 0.0;
    ++stats_.pushes;
    while (true) {
      NodeId u = kNoNode;
      double best = kInf;
      for (NodeId v = 0; v < n; ++v) {
        if (!settled_[v] && dist[v] < best) {
          best = dist[v];
          u = v;
        }
      }
      if (u == kNoNode) return kInf;
      settled_[u] = 1;
      ++stats_.settled;
      if (u == t) return dist[t];
      RelaxArcs(graph_, u, best, dist, stats_, [&](NodeId w, double nd) {
        if (dist[w] == kInf) {
          ++stats_.pushes;
        } else {
          ++stats_.decrease_keys;
        }
        dist[w] = nd;
      });
    }
  }

  const Graph& graph_;
  std::vector<double> dist_;
  std::vector<std::uint8_t> settled_;
};

/// Breadth-first search for unit weights; a FIFO queue replaces the heap.
class BfsQuery final : public ShortestPathQuery {
 public:
  explicit BfsQuery(const Graph& graph)
      : ShortestPathQuery(graph.num_nodes()), graph_(graph), dist_(graph.num_nodes(), kInf) {
    queue_.resize(graph.num_nodes());
  }

  void RunOneToAll(NodeId source, std::span<double> distances) override {
    std::fill(distances.begin(), distances.end(), kInf);
    Run(source, kNoNode, distances.data(), nullptr);
  }
  double RunPointToPoint(NodeId s, NodeId t) override {
    std::size_t visited = 0;
    const double d = Run(s, t, dist_.data(), &visited);
    // Every labelled node is in queue_[0, visited): reset exactly those.
    for (std::size_t i = 0; i < visited; ++i) dist_[queue_[i]] = kInf;
    return d;
  }

 private:
  double Run(NodeId s, NodeId t, double* dist, std::size_t* visited) {
    ++stats_.queries;
    const auto& offsets = graph_.offsets();
    const NodeId* heads = graph_.heads().data();
    std::size_t head = 0;
    std::size_t tail = 0;
    dist[s] = 0.0;
    queue_[tail++] = s;
    ++stats_.pushes;
    double result = kInf;
    while (head < tail) {
      const NodeId u = queue_[head++];
      ++stats_.settled;
      if (u == t) {
        result = dist[t];
        break;
      }
      const double next = dist[u] + 1.0;
      const std::uint32_t end = offsets[u + 1];
      stats_.relaxed += end - offsets[u];
      for (std::uint32_t k = offsets[u]; k < end; ++k) {
        const NodeId w = heads[k];
        if (dist[w] == kInf) {
          dist[w] = next;
          queue_[tail++] = w;
          ++stats_.pushes;
        }
      }
    }
    if (visited != nullptr) *visited = tail;
    return result;
  }

  const Graph& graph_;
  std::vector<double> dist_;
  std::vector<NodeId> queue_;
};

/// Shortest-path tree from `root` with a binary heap: distances, parents (kNoNode for the root and
/// unreachable nodes) and the settle order. Used by landmark selection.
void ShortestPathTree(const Graph& graph, NodeId root, std::vector<double>& dist,
                      std::vector<NodeId>& parent, std::vector<NodeId>& order);

}  // namespace ggk::internal
