#include "ggk/graph/shortest_path_engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "bidirectional_query.h"
#include "dijkstra_queries.h"
#include "ggk/core/error.h"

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

class BfsEngine final : public ShortestPathEngine {
 public:
  explicit BfsEngine(const Options& options) : ShortestPathEngine(options) {}
  void Prepare(const Graph& graph) override {
    if (!graph.has_unit_weights()) {
      for (NodeId u = 0; u < graph.num_nodes(); ++u) {
        const auto weights = graph.Weights(u);
        for (std::size_t k = 0; k < weights.size(); ++k) {
          if (weights[k] != 1.0) {
            throw InvalidArgument(fmt::format(
                "engine bfs needs unit weights, but arc {} -> {} has weight {}; use the binary "
                "engine for weighted graphs",
                u, graph.Neighbors(u)[k], weights[k]));
          }
        }
      }
    }
  }
  std::unique_ptr<ShortestPathQuery> CreateQuery() const override {
    return std::make_unique<internal::BfsQuery>(*graph_);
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
  if (stats != nullptr) {
    for (const QueryStats& s : per_thread) *stats += s;
  }
  return table;
}

}  // namespace ggk
