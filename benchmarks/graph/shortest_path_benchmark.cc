// Shortest-path engines side by side with Boost.Graph on the same graphs and sources.
//
//   cmake --preset release && cmake --build build -j2 --target shortest_path_benchmark
//   build/benchmarks/graph/shortest_path_benchmark [--benchmark_filter=grid1e6]
//   build/benchmarks/graph/shortest_path_benchmark --graph my.gr [--graph other.mtx] [--sources K]
//       --benchmark_filter=file:     # a user's graphs (also GGK_BENCHMARK_GRAPHS=FOLDER: every
//                                     # .gr and .mtx file in it)
//
// Graphs: random grid mazes with 20% walls (largest component; about 1e3, 1e4, 1e5, 1e6 nodes;
// unit weights and integer weights 1..100; 30 to 300 nodes for the naive crossover), an
// 8-nearest-neighbour graph of 5e4 random points in 8 dimensions, complete graphs of 100 to 3000
// nodes (where the naive engine can win), and the user's files ("file:NAME"). Every instance is
// built on first use, so a filter that selects one builds only that one. One-to-all queries cycle
// through K fixed sources k n / K (default 8); point-to-point queries through 256 fixed random
// pairs. Counters: settled and relaxed per query, settled nodes per second.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/graph_file.h"
#include "ggk/graph/knn_graph.h"
#include "ggk/graph/node_pairs.h"
#include "ggk/graph/shortest_path_engine.h"

namespace {

using ggk::Graph;
using ggk::NodeId;
using ggk::ShortestPathAlgorithm;

struct Instance {
  std::string name;
  Graph graph;
  std::vector<NodeId> sources;
  std::vector<ggk::NodePair> pairs;
};

// One-to-all sources per instance (--sources).
NodeId g_num_sources = 8;

Instance MakeInstance(std::string name, Graph graph) {
  Instance instance{std::move(name), std::move(graph), {}, {}};
  const NodeId n = instance.graph.num_nodes();
  const NodeId k = std::min(g_num_sources, n);
  for (NodeId i = 0; i < k; ++i)
    instance.sources.push_back(static_cast<NodeId>(static_cast<std::uint64_t>(i) * n / k));
  ggk::Rng rng = ggk::Rng::ForStream(1, 0, ggk::StreamPurpose::kQueries);
  instance.pairs = ggk::RandomNodePairs(256, n, rng);
  return instance;
}

Instance Grid(int target_nodes, bool unit) {
  ggk::RandomGridGraphOptions options;
  const int side = static_cast<int>(std::ceil(std::sqrt(target_nodes / 0.8)));
  options.maze.width = options.maze.height = side;
  options.maze.wall_probability = 0.2;
  options.maze.seed = 1;
  options.weights = unit ? ggk::GridWeights::kUnit : ggk::GridWeights::kRandomInteger;
  const std::string size = target_nodes >= 1000000  ? "1e6"
                           : target_nodes >= 100000 ? "1e5"
                           : target_nodes >= 10000  ? "1e4"
                           : target_nodes >= 1000   ? "1e3"
                                                    : std::to_string(target_nodes);
  return MakeInstance("grid" + size + (unit ? "_unit" : "_w100"),
                      ggk::GenerateRandomGridGraph(options));
}

// Complete directed graph with integer weights 1..100: the dense case where m = n (n - 1).
Instance Dense(NodeId n) {
  ggk::Rng rng(7);
  std::vector<ggk::Arc> arcs;
  for (NodeId u = 0; u < n; ++u) {
    for (NodeId v = 0; v < n; ++v) {
      if (u != v) arcs.push_back({u, v, 1.0 + static_cast<double>(rng.UniformInt(100))});
    }
  }
  return MakeInstance("dense" + std::to_string(n), Graph::Directed(n, std::move(arcs)));
}

Instance Knn() {
  ggk::KnnGraphOptions options;
  options.num_points = 50000;
  options.dimension = 8;
  options.k = 8;
  return MakeInstance("knn8d_5e4", ggk::GenerateKnnGraph(options));
}

// An instance built on first use (benchmarks run one at a time, so no lock): registration needs
// only its name, size and weight kind.
struct LazyInstance {
  std::string name;
  NodeId nodes = 0;  // exact for files, approximate for generated grids
  bool unit = false;
  bool integer = false;  // the radix engine applies
  std::function<Instance()> make;
  std::unique_ptr<Instance> built;
  const Instance& Get() {
    if (!built) built = std::make_unique<Instance>(make());
    return *built;
  }
};

void Count(benchmark::State& state, const ggk::QueryStats& stats) {
  const double queries = static_cast<double>(std::max<std::uint64_t>(stats.queries, 1));
  state.counters["settled"] = static_cast<double>(stats.settled) / queries;
  state.counters["relaxed"] = static_cast<double>(stats.relaxed) / queries;
  state.counters["settled_per_s"] =
      benchmark::Counter(static_cast<double>(stats.settled), benchmark::Counter::kIsRate);
  state.counters["nodes"] = static_cast<double>(0);
}

std::unique_ptr<const ggk::ShortestPathEngine> Prepared(ShortestPathAlgorithm algorithm,
                                                        const Graph& graph) {
  ggk::ShortestPathEngine::Options options;
  options.algorithm = algorithm;
  options.num_threads = 1;
  options.landmarks.num_landmarks = 16;
  auto engine = ggk::ShortestPathEngine::Create(graph, options);
  return engine;
}

void OneToAll(benchmark::State& state, LazyInstance* lazy, ShortestPathAlgorithm algorithm) {
  const Instance* instance = &lazy->Get();
  const auto engine = Prepared(algorithm, instance->graph);
  const auto query = engine->CreateQuery();
  std::vector<double> dist(instance->graph.num_nodes());
  std::size_t i = 0;
  for (auto _ : state) {
    query->OneToAll(instance->sources[i++ % instance->sources.size()], dist);
    benchmark::DoNotOptimize(dist.data());
  }
  Count(state, query->stats());
  state.counters["nodes"] = instance->graph.num_nodes();
}

void PointToPoint(benchmark::State& state, LazyInstance* lazy, ShortestPathAlgorithm algorithm) {
  const Instance* instance = &lazy->Get();
  const auto engine = Prepared(algorithm, instance->graph);
  const auto query = engine->CreateQuery();
  std::size_t i = 0;
  for (auto _ : state) {
    const ggk::NodePair& p = instance->pairs[i++ % instance->pairs.size()];
    benchmark::DoNotOptimize(query->PointToPoint(p.first, p.second));
  }
  Count(state, query->stats());
  state.counters["nodes"] = instance->graph.num_nodes();
}

// 64 one-to-all searches at once (the kernel centers of a GGK basis): single BFS runs against
// the bit-parallel multi-source BFS, one thread each.
void ManyToAll64(benchmark::State& state, LazyInstance* lazy, ShortestPathAlgorithm algorithm) {
  const Instance* instance = &lazy->Get();
  ggk::ShortestPathEngine::Options options;
  options.algorithm = algorithm;
  options.num_threads = 1;
  const auto engine = ggk::ShortestPathEngine::Create(instance->graph, options);
  const NodeId n = instance->graph.num_nodes();
  std::vector<NodeId> sources;
  for (NodeId i = 0; i < 64; ++i)
    sources.push_back(static_cast<NodeId>(static_cast<std::uint64_t>(i) * n / 64));
  ggk::QueryStats stats;
  for (auto _ : state) {
    const ggk::DistanceTable table = engine->ManyToAll(sources, &stats);
    benchmark::DoNotOptimize(table.Row(0).data());
  }
  Count(state, stats);
  state.counters["nodes"] = n;
}

// Boost.Graph on the same CSR arcs: compressed_sparse_row_graph with a weight property, the
// weights and distances as doubles (ggk's type), or as 32-bit integers on integer-weight graphs
// (the type a Boost user reading a DIMACS file would choose; BM_OneToAll_boost_dijkstra_int).
template <typename W>
struct BoostArc {
  W weight;
};
template <typename W>
using BoostGraphOf =
    boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, BoostArc<W>>;
using BoostGraph = BoostGraphOf<double>;

template <typename W>
BoostGraphOf<W> ToBoost(const Graph& graph) {
  std::vector<std::pair<NodeId, NodeId>> ends;
  std::vector<BoostArc<W>> props;
  for (const ggk::Arc& a : graph.arcs()) {
    ends.emplace_back(a.tail, a.head);
    props.push_back({static_cast<W>(a.weight)});
  }
  return BoostGraphOf<W>(boost::edges_are_sorted, ends.begin(), ends.end(), props.begin(),
                         graph.num_nodes());
}

template <typename W>
void BoostDijkstra(benchmark::State& state, LazyInstance* lazy) {
  const Instance* instance = &lazy->Get();
  const BoostGraphOf<W> g = ToBoost<W>(instance->graph);
  const std::size_t n = instance->graph.num_nodes();
  std::vector<W> dist(n);
  std::vector<typename BoostGraphOf<W>::vertex_descriptor> pred(n);
  std::size_t i = 0;
  for (auto _ : state) {
    boost::dijkstra_shortest_paths(g, instance->sources[i++ % instance->sources.size()],
                                   boost::weight_map(boost::get(&BoostArc<W>::weight, g))
                                       .distance_map(boost::make_iterator_property_map(
                                           dist.begin(), boost::get(boost::vertex_index, g)))
                                       .predecessor_map(boost::make_iterator_property_map(
                                           pred.begin(), boost::get(boost::vertex_index, g))));
    benchmark::DoNotOptimize(dist.data());
  }
  state.counters["nodes"] = static_cast<double>(n);
}

void BoostBfs(benchmark::State& state, LazyInstance* lazy) {
  const Instance* instance = &lazy->Get();
  const BoostGraph g = ToBoost<double>(instance->graph);
  const std::size_t n = instance->graph.num_nodes();
  std::vector<std::uint32_t> dist(n);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto source = instance->sources[i++ % instance->sources.size()];
    std::fill(dist.begin(), dist.end(), 0u);
    boost::breadth_first_search(
        g, source,
        boost::visitor(boost::make_bfs_visitor(boost::record_distances(
            boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g)),
            boost::on_tree_edge()))));
    benchmark::DoNotOptimize(dist.data());
  }
  state.counters["nodes"] = static_cast<double>(n);
}

}  // namespace

// The user's graphs: --graph FILE (repeatable) and every .gr / .mtx file of
// GGK_BENCHMARK_GRAPHS; read here, so that a bad file is reported before anything runs.
std::vector<std::string> UserGraphFiles(int argc, char** argv) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&](const std::string& flag) -> std::string {
      if (arg.rfind(flag + "=", 0) == 0) return arg.substr(flag.size() + 1);
      if (i + 1 >= argc) throw ggk::InvalidArgument(flag + " needs a value");
      return argv[++i];
    };
    if (arg == "--graph" || arg.rfind("--graph=", 0) == 0) {
      files.push_back(value("--graph"));
    } else if (arg == "--sources" || arg.rfind("--sources=", 0) == 0) {
      const std::string text = value("--sources");
      char* end = nullptr;
      const unsigned long k = std::strtoul(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || k < 1 || k > 100000)
        throw ggk::InvalidArgument("--sources '" + text + "' must be an integer in [1, 100000]");
      g_num_sources = static_cast<NodeId>(k);
    } else {
      throw ggk::InvalidArgument("unknown argument '" + arg +
                                 "' (use --graph FILE, --sources K or --benchmark_* flags)");
    }
  }
  if (const char* folder = std::getenv("GGK_BENCHMARK_GRAPHS"); folder != nullptr && *folder) {
    std::error_code error;
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".gr" || ext == ".mtx"))
        found.push_back(entry.path().string());
    }
    if (error) {
      throw ggk::InvalidArgument(std::string("GGK_BENCHMARK_GRAPHS=") + folder +
                                 ": cannot list the folder (" + error.message() + ")");
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  // Instances live for the whole run and are built when a selected benchmark first needs one.
  static std::vector<std::unique_ptr<LazyInstance>> instances;
  try {
    for (const std::string& file : UserGraphFiles(argc, argv)) {
      auto graph = std::make_shared<Graph>(ggk::ReadGraphFile(file));
      const std::string name = "file:" + std::filesystem::path(file).filename().string();
      // The radix engine's own rule decides whether it applies.
      bool integer = true;
      try {
        ggk::ShortestPathEngine::Options radix;
        radix.algorithm = ShortestPathAlgorithm::kRadix;
        ggk::ShortestPathEngine::Create(*graph, radix);
      } catch (const ggk::InvalidArgument&) {
        integer = false;
      }
      instances.push_back(std::make_unique<LazyInstance>(
          LazyInstance{name, graph->num_nodes(), graph->has_unit_weights(), integer,
                       [graph, name] { return MakeInstance(name, *graph); }, nullptr}));
    }
  } catch (const ggk::Error& e) {
    std::cerr << "shortest_path_benchmark: " << e.what() << '\n';
    return 2;
  }
  // 30 to 300 nodes locate the crossover of the naive O(n^2) engine.
  for (int size : {30, 100, 300, 1000, 10000, 100000, 1000000}) {
    for (bool unit : {true, false}) {
      const std::string label = size >= 1000000  ? "1e6"
                                : size >= 100000 ? "1e5"
                                : size >= 10000  ? "1e4"
                                : size >= 1000   ? "1e3"
                                                 : std::to_string(size);
      instances.push_back(std::make_unique<LazyInstance>(
          LazyInstance{"grid" + label + (unit ? "_unit" : "_w100"), static_cast<NodeId>(size), unit,
                       true, [size, unit] { return Grid(size, unit); }, nullptr}));
    }
  }
  instances.push_back(
      std::make_unique<LazyInstance>(LazyInstance{"knn8d_5e4", 50000, false, false, Knn, nullptr}));
  for (NodeId n : {100u, 300u, 1000u, 3000u}) {
    instances.push_back(std::make_unique<LazyInstance>(LazyInstance{
        "dense" + std::to_string(n), n, false, true, [n] { return Dense(n); }, nullptr}));
  }

  const std::vector<ShortestPathAlgorithm> engines = {ShortestPathAlgorithm::kNaive,
                                                      ShortestPathAlgorithm::kBinaryHeap,
                                                      ShortestPathAlgorithm::kBinaryHeapLazy,
                                                      ShortestPathAlgorithm::kFibonacciHeap,
                                                      ShortestPathAlgorithm::kAlt,
                                                      ShortestPathAlgorithm::kBfs,
                                                      ShortestPathAlgorithm::kRadix,
                                                      ShortestPathAlgorithm::kBidirectional,
                                                      ShortestPathAlgorithm::kBidirectionalAlt};
  for (const auto& instance : instances) {
    LazyInstance* in = instance.get();
    const bool unit = in->unit;
    for (ShortestPathAlgorithm e : engines) {
      if (e == ShortestPathAlgorithm::kBfs && !unit) continue;
      if (e == ShortestPathAlgorithm::kRadix && !in->integer) continue;
      // The bidirectional engines' one-to-all is the binary heap: point-to-point only.
      const bool point_to_point_only = e == ShortestPathAlgorithm::kBidirectional ||
                                       e == ShortestPathAlgorithm::kBidirectionalAlt;
      // Naive is O(n^2) per query: run it up to 1e5 nodes to show the crossover.
      if (e == ShortestPathAlgorithm::kNaive && in->nodes > 150000) continue;
      const std::string engine = ggk::ToString(e);
      if (e != ShortestPathAlgorithm::kAlt && !point_to_point_only) {  // ALT's: the binary heap
        benchmark::RegisterBenchmark(("BM_OneToAll_" + engine + "/" + in->name).c_str(), OneToAll,
                                     in, e)
            ->Unit(benchmark::kMillisecond);
      }
      if (e != ShortestPathAlgorithm::kNaive || in->nodes < 20000) {
        benchmark::RegisterBenchmark(("BM_PointToPoint_" + engine + "/" + in->name).c_str(),
                                     PointToPoint, in, e)
            ->Unit(benchmark::kMillisecond);
      }
    }
    benchmark::RegisterBenchmark(("BM_OneToAll_boost_dijkstra/" + in->name).c_str(),
                                 BoostDijkstra<double>, in)
        ->Unit(benchmark::kMillisecond);
    if (in->integer) {
      benchmark::RegisterBenchmark(("BM_OneToAll_boost_dijkstra_int/" + in->name).c_str(),
                                   BoostDijkstra<std::uint32_t>, in)
          ->Unit(benchmark::kMillisecond);
    }
    if (unit) {
      for (ShortestPathAlgorithm e :
           {ShortestPathAlgorithm::kBfs, ShortestPathAlgorithm::kMultiBfs}) {
        benchmark::RegisterBenchmark(
            ("BM_ManyToAll64_" + ggk::ToString(e) + "/" + in->name).c_str(), ManyToAll64, in, e)
            ->Unit(benchmark::kMillisecond);
      }
      benchmark::RegisterBenchmark(("BM_OneToAll_boost_bfs/" + in->name).c_str(), BoostBfs, in)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
