#include "ggk/graph/shortest_path_engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <thread>
#include <vector>

#include "bidirectional_query.h"
#include "dijkstra_queries.h"
#include "ggk/core/error.h"
#include "ggk/core/parallel_for.h"

namespace ggk {
namespace {

template <class Query>
class PlainEngine final : public ShortestPathEngine {
 public:
  explicit PlainEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override {
    if (options_.algorithm == ShortestPathAlgorithm::kNaive && !options_.allow_slow &&
        graph.num_nodes() > kMaxNaiveNodes) {
      throw InvalidArgument(fmt::format(
          "engine naive on {} nodes: one O(n^2) query would take minutes; it is refused above {} "
          "nodes unless forced (--force)",
          graph.num_nodes(), kMaxNaiveNodes));
    }
  }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    return std::make_unique<Query>(*graph_);
  }
};

// The breadth-first engines need every weight to be exactly 1; names the first arc that is not.
void CheckUnitWeights(const Graph& graph, ShortestPathAlgorithm algorithm) {
  if (graph.has_unit_weights()) return;
  for (NodeId u = 0; u < graph.num_nodes(); ++u) {
    const auto weights = graph.Weights(u);
    for (std::size_t k = 0; k < weights.size(); ++k) {
      if (weights[k] != 1.0) {
        throw InvalidArgument(fmt::format(
            "engine {} needs unit weights, but arc {} -> {} has weight {}; use the binary "
            "engine for weighted graphs",
            ToString(algorithm), u, graph.Neighbors(u)[k], weights[k]));
      }
    }
  }
}

class BfsEngine final : public ShortestPathEngine {
 public:
  explicit BfsEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override { CheckUnitWeights(graph, options_.algorithm); }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    return std::make_unique<internal::BfsQuery>(*graph_);
  }
};

// Multi-source BFS (Then et al., "The More the Merrier", VLDB 2014): up to 64 sources share one
// search, bit i of a node's words standing for source i. A level expands every node whose frontier
// word is non-zero once, so sources whose waves overlap share the arc scans. Batches of 64 are
// independent and spread over the threads; row i depends only on sources[i].
class MultiBfsEngine final : public ShortestPathEngine {
 public:
  explicit MultiBfsEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override { CheckUnitWeights(graph, options_.algorithm); }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    return std::make_unique<internal::BfsQuery>(*graph_);
  }
  bool batches_sources() const override { return true; }

 protected:
  void RunManyToAll(std::span<const NodeId> sources, DistanceTable& table,
                    QueryStats& stats) const override {
    const std::size_t batches = (sources.size() + 63) / 64;
    std::vector<QueryStats> per_batch(batches);
    ParallelFor(
        batches, options_.num_threads,
        [&](std::size_t begin, std::size_t end) {
          Workspace w(graph_->num_nodes());
          for (std::size_t b = begin; b < end; ++b) {
            const std::size_t first = 64 * b;
            const std::size_t count = std::min<std::size_t>(64, sources.size() - first);
            Batch(sources.subspan(first, count), first, table, w, per_batch[b]);
          }
        },
        /*min_chunk=*/1);
    for (const QueryStats& s : per_batch) stats += s;
  }

 private:
  // Levels are kept node-major while the batch runs (the 64 levels of a node in one 128-byte
  // run), so a level's writes touch one or two cache lines per node instead of one line per
  // source in 64 rows of the table; the table is filled at the end, a block of nodes at a time.
  // kUnset marks a pair not reached yet; levels count from `base`, and on graphs of diameter
  // above kUnset - 1 the buffer is flushed into the table and restarted.
  using Level = std::uint16_t;
  static constexpr Level kUnset = 0xFFFF;
  static constexpr NodeId kFlushBlock = 64;

  struct Workspace {
    explicit Workspace(NodeId n)
        : seen(n, 0),
          frontier(n, 0),
          next(n, 0),
          levels(64 * static_cast<std::size_t>(n), kUnset) {}
    std::vector<std::uint64_t> seen, frontier, next;
    std::vector<Level> levels;  // levels[64 v + i]: source i's level at node v, minus base
    std::vector<NodeId> active, reached, touched;
  };

  // Rows first_row .. first_row + count - 1 of the table from the buffer, which is left unset.
  // The first flush of a batch writes every entry (+infinity where unset); a later one, after
  // the diameter outgrew the buffer, only the entries set since.
  static void Flush(Workspace& w, double base, bool first_flush, std::size_t first_row,
                    std::size_t count, NodeId n, DistanceTable& table) {
    for (NodeId v0 = 0; v0 < n; v0 += kFlushBlock) {
      const NodeId v1 = std::min<NodeId>(n, v0 + kFlushBlock);
      for (std::size_t i = 0; i < count; ++i) {
        double* row = table.MutableRow(first_row + i).data();
        for (NodeId v = v0; v < v1; ++v) {
          Level& l = w.levels[64 * static_cast<std::size_t>(v) + i];
          if (l != kUnset) {
            row[v] = base + static_cast<double>(l);
            l = kUnset;
          } else if (first_flush) {
            row[v] = internal::kInf;
          }
        }
      }
    }
  }

  void Batch(std::span<const NodeId> sources, std::size_t first_row, DistanceTable& table,
             Workspace& w, QueryStats& stats) const {
    const Graph& g = *graph_;
    const NodeId n = g.num_nodes();
    const auto& offsets = g.offsets();
    const NodeId* heads = g.heads().data();
    for (std::size_t i = 0; i < sources.size(); ++i) {
      const NodeId s = sources[i];
      w.levels[64 * static_cast<std::size_t>(s) + i] = 0;
      if (w.seen[s] == 0) {
        w.active.push_back(s);
        w.touched.push_back(s);
      }
      w.seen[s] |= std::uint64_t{1} << i;
      w.frontier[s] |= std::uint64_t{1} << i;
    }
    stats.queries += sources.size();
    stats.pushes += sources.size();
    stats.settled += sources.size();
    std::uint64_t labelled = 0;  // (source, node) pairs reached after the sources
    double base = 0.0;           // the level that buffer entry 0 stands for
    bool flushed = false;
    for (double level = 1.0; !w.active.empty(); level += 1.0) {
      if (level - base >= static_cast<double>(kUnset)) {
        Flush(w, base, !flushed, first_row, sources.size(), n, table);
        flushed = true;
        base = level;
      }
      const auto stored = static_cast<Level>(level - base);
      for (NodeId u : w.active) {
        const std::uint64_t f = w.frontier[u];
        stats.relaxed += offsets[u + 1] - offsets[u];
        for (auto k = offsets[u]; k < offsets[u + 1]; ++k) {
          const NodeId v = heads[k];
          const std::uint64_t bits = f & ~w.seen[v];
          if (bits == 0) continue;
          if (w.next[v] == 0) w.reached.push_back(v);
          w.next[v] |= bits;
        }
      }
      for (NodeId u : w.active) w.frontier[u] = 0;
      w.active.clear();
      for (NodeId v : w.reached) {
        std::uint64_t bits = w.next[v];
        w.next[v] = 0;
        if (w.seen[v] == 0) w.touched.push_back(v);
        w.seen[v] |= bits;
        w.frontier[v] = bits;
        w.active.push_back(v);
        Level* levels = w.levels.data() + 64 * static_cast<std::size_t>(v);
        for (; bits != 0; bits &= bits - 1) {
          levels[std::countr_zero(bits)] = stored;
          ++labelled;
        }
      }
      w.reached.clear();
    }
    stats.settled += labelled;
    stats.pushes += labelled;
    Flush(w, base, !flushed, first_row, sources.size(), n, table);
    for (NodeId v : w.touched) w.seen[v] = 0;
    w.touched.clear();
  }
};

class AltEngine final : public ShortestPathEngine {
 public:
  explicit AltEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override {
    index_ = LandmarkIndex::Build(graph, options_.landmarks);
  }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    return std::make_unique<AltQuery>(*graph_, index_);
  }
  const LandmarkIndex* landmark_index() const override { return &index_; }

 private:
  // One-to-all queries gain nothing from a target-directed potential: they run plain Dijkstra.
  class AltQuery final : public ShortestPathQuery {
   public:
    AltQuery(const Graph& graph, const LandmarkIndex& index)
        : ShortestPathQuery(graph.num_nodes()), dijkstra_(graph), astar_(graph, &index) {}
    void RunOneToAll(NodeId source, std::span<double> distances) override {
      dijkstra_.OneToAll(source, distances);
      Collect(dijkstra_);
    }
    double RunPointToPoint(NodeId s, NodeId t) override {
      const double d = astar_.PointToPoint(s, t);
      Collect(astar_);
      return d;
    }

   private:
    void Collect(ShortestPathQuery& inner) {
      stats_ += inner.stats();
      inner.ResetStats();
    }
    internal::HeapQuery<BinaryHeap> dijkstra_;
    internal::HeapQuery<BinaryHeap> astar_;
  };

  LandmarkIndex index_;
};

// Integer weights for the radix heap: every weight an integer in [0, 2^32), every path length
// (at most (n - 1) times the largest weight) below 2^53, where doubles hold integers exactly.
class RadixEngine final : public ShortestPathEngine {
 public:
  explicit RadixEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override {
    double largest = 0.0;
    for (NodeId u = 0; u < graph.num_nodes(); ++u) {
      const auto weights = graph.Weights(u);
      for (std::size_t k = 0; k < weights.size(); ++k) {
        const double w = weights[k];
        if (w != std::floor(w) || w >= 4294967296.0) {
          throw InvalidArgument(fmt::format(
              "engine radix needs integer weights below 2^32, but arc {} -> {} has weight {}; use "
              "the binary engine",
              u, graph.Neighbors(u)[k], w));
        }
        largest = std::max(largest, w);
      }
    }
    if (largest * std::max<double>(1.0, graph.num_nodes() - 1.0) >= 9007199254740992.0) {
      throw InvalidArgument(fmt::format(
          "engine radix: paths of up to {} arcs of weight {} can exceed 2^53, where doubles stop "
          "being exact integers; use the binary engine",
          graph.num_nodes() - 1, largest));
    }
  }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    return std::make_unique<internal::RadixQuery>(*graph_);
  }
};

// Bidirectional search, with ALT's landmarks for kBidirectionalAlt; the backward search runs on
// the reversed graph (the graph itself when it is symmetric).
class BidirectionalEngine final : public ShortestPathEngine {
 public:
  explicit BidirectionalEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override {
    if (!graph.is_symmetric()) reversed_ = graph.Reversed();
    if (options_.algorithm == ShortestPathAlgorithm::kBidirectionalAlt)
      index_ = LandmarkIndex::Build(graph, options_.landmarks);
  }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    const bool alt = options_.algorithm == ShortestPathAlgorithm::kBidirectionalAlt;
    return std::make_unique<internal::BidirectionalQuery>(
        *graph_, reversed_.num_nodes() > 0 ? reversed_ : *graph_, alt ? &index_ : nullptr);
  }
  const LandmarkIndex* landmark_index() const override {
    return options_.algorithm == ShortestPathAlgorithm::kBidirectionalAlt ? &index_ : nullptr;
  }

 private:
  Graph reversed_;
  LandmarkIndex index_;
};

}  // namespace

std::string ToString(ShortestPathAlgorithm algorithm) {
  return EnumToString(kShortestPathAlgorithmNames, algorithm);
}

ShortestPathAlgorithm ShortestPathAlgorithmFromString(std::string_view text) {
  return EnumFromString(kShortestPathAlgorithmNames, text, "engine");
}

void ShortestPathEngine::Options::Validate() const {
  if (num_threads < 0) {
    throw InvalidArgument(
        fmt::format("ShortestPathEngine: num_threads = {} must be >= 0 (0 = all hardware threads)",
                    num_threads));
  }
  if (algorithm == ShortestPathAlgorithm::kAlt ||
      algorithm == ShortestPathAlgorithm::kBidirectionalAlt)
    landmarks.Validate();
}

void ShortestPathQuery::OneToAll(NodeId source, std::span<double> distances) {
  if (source >= num_nodes_ || distances.size() != num_nodes_) {
    throw InvalidArgument(
        fmt::format("one-to-all query: source {} must be in [0, {}) and the output must have {} "
                    "entries, not {}",
                    source, num_nodes_, num_nodes_, distances.size()));
  }
  RunOneToAll(source, distances);
}

double ShortestPathQuery::PointToPoint(NodeId s, NodeId t) {
  if (s >= num_nodes_ || t >= num_nodes_) {
    throw InvalidArgument(
        fmt::format("point-to-point query {} -> {}: nodes are in [0, {})", s, t, num_nodes_));
  }
  return RunPointToPoint(s, t);
}

std::unique_ptr<const ShortestPathEngine> ShortestPathEngine::Create(const Graph& graph,
                                                                     const Options& options) {
  options.Validate();
  std::unique_ptr<ShortestPathEngine> engine;
  switch (options.algorithm) {
    case ShortestPathAlgorithm::kNaive:
      engine = std::make_unique<PlainEngine<internal::NaiveQuery>>(options);
      break;
    case ShortestPathAlgorithm::kBinaryHeap:
      engine = std::make_unique<PlainEngine<internal::HeapQuery<BinaryHeap>>>(options);
      break;
    case ShortestPathAlgorithm::kBinaryHeapLazy:
      engine = std::make_unique<PlainEngine<internal::LazyHeapQuery>>(options);
      break;
    case ShortestPathAlgorithm::kFibonacciHeap:
      engine = std::make_unique<PlainEngine<internal::HeapQuery<FibonacciHeap>>>(options);
      break;
    case ShortestPathAlgorithm::kAlt:
      engine = std::make_unique<AltEngine>(options);
      break;
    case ShortestPathAlgorithm::kBfs:
      engine = std::make_unique<BfsEngine>(options);
      break;
    case ShortestPathAlgorithm::kRadix:
      engine = std::make_unique<RadixEngine>(options);
      break;
    case ShortestPathAlgorithm::kBidirectional:
    case ShortestPathAlgorithm::kBidirectionalAlt:
      engine = std::make_unique<BidirectionalEngine>(options);
      break;
    case ShortestPathAlgorithm::kMultiBfs:
      engine = std::make_unique<MultiBfsEngine>(options);
      break;
  }
  GGK_CHECK(engine != nullptr);
  engine->graph_ = &graph;
  engine->Prepare(graph);
  return engine;
}

DistanceTable ShortestPathEngine::ManyToAll(std::span<const NodeId> sources,
                                            QueryStats* stats) const {
  const NodeId n = graph_->num_nodes();
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (sources[i] >= n) {
      throw InvalidArgument(
          fmt::format("source {} (position {}) is outside [0, {})", sources[i], i, n));
    }
  }
  DistanceTable table(std::vector<NodeId>(sources.begin(), sources.end()), n);
  if (sources.empty()) return table;
  QueryStats work;
  RunManyToAll(sources, table, work);
  if (stats != nullptr) *stats += work;
  return table;
}

void ShortestPathEngine::RunManyToAll(std::span<const NodeId> sources, DistanceTable& table,
                                      QueryStats& stats) const {
  std::size_t threads = options_.num_threads > 0
                            ? static_cast<std::size_t>(options_.num_threads)
                            : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, sources.size());
  std::atomic<std::size_t> next{0};
  std::vector<QueryStats> per_thread(threads);
  const auto work = [&](std::size_t worker) {
    const std::unique_ptr<ShortestPathQuery> query = CreateQuery();
    for (std::size_t i = next.fetch_add(1); i < sources.size(); i = next.fetch_add(1)) {
      query->OneToAll(sources[i], table.MutableRow(i));
    }
    per_thread[worker] = query->stats();
  };
  if (threads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work, t);
    for (auto& th : pool) th.join();
  }
  for (const QueryStats& s : per_thread) stats += s;
}

}  // namespace ggk
