#pragma once
/// \file
/// Interchangeable shortest-path engines behind one interface.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "ggk/core/enum_names.h"
#include "ggk/graph/distance_table.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/landmark_index.h"
#include "ggk/graph/query_stats.h"

namespace ggk {

/// The engines.
/// - kNaive: Dijkstra with an array scan for the minimum, O(n^2).
/// - kBinaryHeap: Dijkstra with an indexed binary heap and decrease-key, O((n + m) log n).
/// - kBinaryHeapLazy: Dijkstra with a plain binary heap and re-insertion instead of decrease-key.
/// - kFibonacciHeap: Dijkstra with ggk's Fibonacci heap, O(n log n + m).
/// - kAlt: A* with landmarks for point-to-point queries (exact); one-to-all runs kBinaryHeap.
/// - kBfs: breadth-first search; only for graphs whose weights are all exactly 1.
/// - kRadix: Dijkstra with a radix heap (monotone integer keys), O(m + n log C); only for integer
///   weights below 2^32 whose path lengths stay below 2^53 (the engine checks).
/// - kBidirectional: bidirectional Dijkstra for point-to-point queries (forward from s, backward
///   from t on the reversed graph); one-to-all runs kBinaryHeap.
/// - kBidirectionalAlt: bidirectional search with ALT's landmarks (average potentials);
///   one-to-all runs kBinaryHeap.
/// - kMultiBfs: breadth-first search from up to 64 sources at once, one bit per source in a
///   64-bit word per node (Then et al. 2014), for ManyToAll on unit weights; single queries run
///   kBfs.
/// All engines return bit-identical distances (the floating-point shortest-path fixed point); the
/// bidirectional ones sum their answer along the meeting path from the source, which equals the
/// forward sum whenever the shortest path is unique and always for integer weights.
enum class ShortestPathAlgorithm {
  kNaive,
  kBinaryHeap,
  kBinaryHeapLazy,
  kFibonacciHeap,
  kAlt,
  kBfs,
  kRadix,
  kBidirectional,
  kBidirectionalAlt,
  kMultiBfs
};
/// The names of ShortestPathAlgorithm, in the order the command line and configs list them.
inline constexpr std::array<EnumName<ShortestPathAlgorithm>, 10> kShortestPathAlgorithmNames = {{
    {ShortestPathAlgorithm::kNaive, "naive"},
    {ShortestPathAlgorithm::kBinaryHeap, "binary"},
    {ShortestPathAlgorithm::kBinaryHeapLazy, "binary-lazy"},
    {ShortestPathAlgorithm::kFibonacciHeap, "fibonacci"},
    {ShortestPathAlgorithm::kAlt, "alt"},
    {ShortestPathAlgorithm::kBfs, "bfs"},
    {ShortestPathAlgorithm::kRadix, "radix"},
    {ShortestPathAlgorithm::kBidirectional, "bidirectional"},
    {ShortestPathAlgorithm::kBidirectionalAlt, "bidirectional-alt"},
    {ShortestPathAlgorithm::kMultiBfs, "multi-bfs"},
}};

/// "naive", "binary", "binary-lazy", "fibonacci", "alt", "bfs".
std::string ToString(ShortestPathAlgorithm algorithm);
ShortestPathAlgorithm ShortestPathAlgorithmFromString(std::string_view text);

/// A per-thread query object: owns the workspace (distance labels, heap) sized once for the
/// graph and reused by every query; never allocates per query. Not thread-safe: one per thread.
/// Each query checks its arguments once, then runs the engine's loop (one virtual call a query).
class ShortestPathQuery {
 public:
  virtual ~ShortestPathQuery() = default;
  /// Distances from `source` to every node into `distances` (size num_nodes).
  /// \throws InvalidArgument when source is out of range or distances has the wrong size.
  void OneToAll(NodeId source, std::span<double> distances);
  /// Distance from s to t (+infinity when unreachable); stops as soon as t is settled.
  /// \throws InvalidArgument when s or t is out of range.
  double PointToPoint(NodeId s, NodeId t);
  /// Counters accumulated since construction or the last ResetStats().
  const QueryStats& stats() const { return stats_; }
  void ResetStats() { stats_ = QueryStats(); }
  NodeId num_nodes() const { return num_nodes_; }

 protected:
  explicit ShortestPathQuery(NodeId num_nodes) : num_nodes_(num_nodes) {}
  /// The engine's loops; arguments are already checked.
  virtual void RunOneToAll(NodeId source, std::span<double> distances) = 0;
  virtual double RunPointToPoint(NodeId s, NodeId t) = 0;
  QueryStats stats_;

 private:
  NodeId num_nodes_;
};

/// Preprocessed, immutable state of one engine on one graph (shape of Ceres' linear solvers:
/// enum, validated Options, factory; RoutingKit's split of an immutable index from per-thread
/// queries). Built in one step by Create, never changed after; create one query object per
/// thread.
class ShortestPathEngine {
 public:
  struct Options {
    ShortestPathAlgorithm algorithm = ShortestPathAlgorithm::kBinaryHeap;
    /// ALT only: landmark count, strategy and seed.
    LandmarkIndex::Options landmarks;
    /// Threads of ManyToAll; 0 = all hardware threads. Results do not depend on it.
    int num_threads = 0;
    /// The naive O(n^2) engine refuses graphs of more than kMaxNaiveNodes nodes, where one query
    /// takes minutes, unless this is true (`--force` on the command line).
    bool allow_slow = false;
    /// Throws InvalidArgument naming the field, value and rule.
    void Validate() const;
  };

  /// Largest graph the naive engine accepts without Options::allow_slow (one query is about
  /// n^2 = 1e10 steps there).
  static constexpr NodeId kMaxNaiveNodes = 100'000;

  virtual ~ShortestPathEngine() = default;
  /// Validates options and builds the engine for `graph`, which must outlive the engine: ALT
  /// selects its landmarks here.
  /// \throws InvalidArgument for invalid options, BFS on a graph with a weight other than 1
  ///   (naming the arc), or the naive engine on a graph above kMaxNaiveNodes without allow_slow.
  static std::unique_ptr<const ShortestPathEngine> Create(const Graph& graph,
                                                          const Options& options);

  /// A new query object with its own workspace. Thread-safe.
  virtual std::unique_ptr<ShortestPathQuery> CreateQuery() const = 0;

  /// One-to-all from every source, sources spread over num_threads threads, each with one query
  /// object (kMultiBfs: batches of 64 sources searched together). Row i of the result depends
  /// only on sources[i]. Adds the work to *stats if given.
  /// \throws InvalidArgument when a source id is out of range.
  DistanceTable ManyToAll(std::span<const NodeId> sources, QueryStats* stats = nullptr) const;
  /// Whether ManyToAll answers its sources together (kMultiBfs), so that a single source's time
  /// is not measurable on its own.
  virtual bool batches_sources() const { return false; }

  const Options& options() const { return options_; }
  /// The graph the engine was built for.
  const Graph& graph() const { return *graph_; }
  /// ALT: the landmark index (nullptr for other engines).
  virtual const LandmarkIndex* landmark_index() const { return nullptr; }

 protected:
  explicit ShortestPathEngine(const Options& options) : options_(options) {}
  /// Called once, by Create: the engine's own preprocessing of `graph`.
  virtual void Prepare(const Graph& graph) = 0;
  /// ManyToAll after its checks: fills `table` (sources x nodes) and adds the work to `stats`.
  /// The default runs one query object per thread over the sources.
  virtual void RunManyToAll(std::span<const NodeId> sources, DistanceTable& table,
                            QueryStats& stats) const;
  Options options_;
  const Graph* graph_ = nullptr;
};

}  // namespace ggk
