#pragma once
// Private: bidirectional Dijkstra and bidirectional ALT for point-to-point queries; one-to-all
// queries run plain Dijkstra (a second search front gains nothing there).

#include <cstdint>
#include <vector>

#include "dijkstra_queries.h"

namespace ggk::internal {

/// Searches forward from s on the graph and backward from t on the reversed graph, advancing the
/// side that has settled fewer nodes (ties: forward), and keeps mu, the shortest s-t path seen
/// where the two fronts touch (an arc u -> w relaxed by one side into a node the other has
/// labelled). It stops when the two smallest keys add up to at least mu (Pohl 1971); the stopping
/// rule holds whichever side advances. Balancing the settled counts settles 5-10% fewer nodes
/// than advancing the smaller key on weighted grids (docs/graph.md).
///
/// With landmarks (bidirectional ALT; Goldberg and Harrelson 2005) keys carry the average
/// potential p(v) = (pi_t(v) - pi_s(v)) / 2 forward and -p(v) backward, pi_t(v) and pi_s(v) the
/// landmark lower bounds of d(v, t) and d(s, v); both reduced costs are then non-negative and the
/// same stopping rule holds. A node the landmarks prove cut off from t (forward) or from s
/// (backward) is never queued, and neither is a label d with d + (the node's full landmark
/// bound to the far end) >= mu: every s-t path through it is at least mu (pruning; a node whose
/// label was queued before mu dropped that far is popped but not scanned). Pruning settles 2-3%
/// fewer nodes on weighted grids.
///
/// The answer is summed again along the meeting path from s in path order, the way a forward
/// search adds its labels, so it equals the other engines' bit for bit when the shortest path is
/// unique (and always for integer weights).
class BidirectionalQuery final : public ShortestPathQuery {
 public:
  BidirectionalQuery(const Graph& forward, const Graph& backward, const LandmarkIndex* landmarks)
      : ShortestPathQuery(forward.num_nodes()),
        dijkstra_(forward),
        landmarks_(landmarks),
        sides_{Side(forward), Side(backward)} {}

  void RunOneToAll(NodeId source, std::span<double> distances) override {
    dijkstra_.OneToAll(source, distances);
    stats_ += dijkstra_.stats();
    dijkstra_.ResetStats();
  }

  double RunPointToPoint(NodeId s, NodeId t) override {
    ++stats_.queries;
    if (s == t) {
      ++stats_.settled;
      return 0.0;
    }
    s_ = s;
    t_ = t;
    mu_ = kInf;
    meet_side_ = -1;
    std::int64_t settled[2] = {0, 0};
    Label(0, s, 0.0, kNoNode, 0.0);
    Label(1, t, 0.0, kNoNode, 0.0);
    while (!sides_[0].heap.empty() && !sides_[1].heap.empty()) {
      const double top0 = sides_[0].heap.TopKey();
      const double top1 = sides_[1].heap.TopKey();
      if (top0 + top1 >= mu_) break;
      const int side = settled[0] <= settled[1] ? 0 : 1;
      ++settled[side];
      Advance(side);
    }
    const double result = mu_ < kInf ? Resum() : kInf;
    for (Side& side : sides_) {
      side.heap.Clear();
      for (NodeId v : side.touched) {
        side.dist[v] = kInf;
        side.parent[v] = kNoNode;
      }
      side.touched.clear();
    }
    return result;
  }

 private:
  struct Side {
    explicit Side(const Graph& g)
        : graph(&g),
          heap(g.num_nodes()),
          dist(g.num_nodes(), kInf),
          potential(g.num_nodes(), 0.0),
          bound(g.num_nodes(), 0.0),
          parent(g.num_nodes(), kNoNode),
          via(g.num_nodes(), 0.0) {}
    const Graph* graph;
    BinaryHeap heap;
    std::vector<double> dist;
    std::vector<double> potential;  // this side's key offset, set when a node is first labelled
    std::vector<double> bound;      // the landmark lower bound from the node to the other end
    std::vector<NodeId> parent;     // the previous node of this side's search
    std::vector<double> via;        // the weight of the arc from parent
    std::vector<NodeId> touched;
  };

  // The key offset of v on `side` (+infinity when the landmarks cut v off) and the landmark
  // lower bound of the distance from v to this side's far end (d(v, t) forward, d(s, v)
  // backward; 0 without landmarks).
  void Potential(int side, NodeId v, double* potential, double* bound) const {
    *potential = 0.0;
    *bound = 0.0;
    if (landmarks_ == nullptr) return;
    const double to_t = landmarks_->LowerBound(v, t_);
    const double from_s = landmarks_->LowerBound(s_, v);
    if ((side == 0 && to_t == kInf) || (side == 1 && from_s == kInf)) {
      *potential = kInf;
      return;
    }
    const double p = 0.5 * ((to_t == kInf ? 0.0 : to_t) - (from_s == kInf ? 0.0 : from_s));
    *potential = side == 0 ? p : -p;
    *bound = side == 0 ? to_t : from_s;
  }

  // Gives v the label d on `side` (new or better), queued with its key.
  void Label(int side, NodeId v, double d, NodeId from, double weight) {
    Side& x = sides_[side];
    if (x.dist[v] == kInf) {
      x.touched.push_back(v);
      Potential(side, v, &x.potential[v], &x.bound[v]);
    }
    x.dist[v] = d;
    x.parent[v] = from;
    x.via[v] = weight;
    // Pruned: every s-t path through v with this label is at least mu.
    if (x.potential[v] == kInf || d + x.bound[v] >= mu_) return;
    const double key = d + x.potential[v];
    if (x.heap.Contains(v)) {
      x.heap.DecreaseKey(v, key);
      ++stats_.decrease_keys;
    } else {
      x.heap.Push(v, key);
      ++stats_.pushes;
    }
  }

  void Advance(int side) {
    Side& x = sides_[side];
    const Side& other = sides_[1 - side];
    const NodeId u = x.heap.Pop();
    ++stats_.settled;
    const double du = x.dist[u];
    if (du + x.bound[u] >= mu_) return;  // pruned since it was queued: mu has dropped
    const auto& offsets = x.graph->offsets();
    const NodeId* heads = x.graph->heads().data();
    const double* weights = x.graph->weights().data();
    stats_.relaxed += offsets[u + 1] - offsets[u];
    for (auto k = offsets[u]; k < offsets[u + 1]; ++k) {
      const NodeId w = heads[k];
      const double nd = du + weights[k];
      if (nd < x.dist[w]) Label(side, w, nd, u, weights[k]);
      if (other.dist[w] < kInf && nd + other.dist[w] < mu_) {
        mu_ = nd + other.dist[w];
        meet_side_ = side;
        meet_u_ = u;
        meet_w_ = w;
        meet_weight_ = weights[k];
      }
    }
  }

  // mu summed in path order from s: the forward labels to the meeting arc, the arc, then the
  // backward search's arcs one by one towards t.
  double Resum() const {
    const Side& f = sides_[0];
    const Side& b = sides_[1];
    // The meeting arc in forward direction: a -> c with weight w.
    const NodeId a = meet_side_ == 0 ? meet_u_ : meet_w_;
    const NodeId c = meet_side_ == 0 ? meet_w_ : meet_u_;
    double d = f.dist[a] + meet_weight_;
    for (NodeId v = c; v != t_ && b.parent[v] != kNoNode; v = b.parent[v]) d += b.via[v];
    return d;
  }

  HeapQuery<BinaryHeap> dijkstra_;
  const LandmarkIndex* landmarks_;
  Side sides_[2];
  NodeId s_ = 0;
  NodeId t_ = 0;
  double mu_ = kInf;
  int meet_side_ = -1;
  NodeId meet_u_ = 0;
  NodeId meet_w_ = 0;
  double meet_weight_ = 0.0;
};

}  // namespace ggk::internal
