// Shortest-path engines side by side with Boost.Graph on the same graphs and sources.
//
//   cmake --preset release && cmake --build build -j2 --target shortest_path_benchmark
//   build/benchmarks/graph/shortest_path_benchmark [--benchmark_filter=grid1e6]
//
// Graphs: random grid mazes with 20% walls (largest component; about 1e3, 1e4, 1e5, 1e6 nodes;
// unit weights and integer weights 1..100; 30 to 300 nodes for the naive crossover) and an
// 8-nearest-neighbour graph of 5e4 random points in 8 dimensions, and complete graphs of 100 to
// 3000 nodes (where the naive engine can win). One-to-all queries cycle through 8 fixed sources;
// point-to-point queries through 256 fixed random pairs. Counters: settled and relaxed per query,
// settled nodes per second.

#include <benchmark/benchmark.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ggk/graph/grid_graph.h"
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

Instance MakeInstance(std::string name, Graph graph) {
  Instance instance{std::move(name), std::move(graph), {}, {}};
  const NodeId n = instance.graph.num_nodes();
  for (NodeId k = 0; k < 8; ++k)
    instance.sources.push_back(static_cast<NodeId>(static_cast<std::uint64_t>(k) * n / 8));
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

void OneToAll(benchmark::State& state, const Instance* instance, ShortestPathAlgorithm algorithm) {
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

void PointToPoint(benchmark::State& state, const Instance* instance,
                  ShortestPathAlgorithm algorithm) {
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

// Boost.Graph on the same CSR arcs: compressed_sparse_row_graph with a weight property.
struct BoostArc {
  double weight;
};
using BoostGraph =
    boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, BoostArc>;

BoostGraph ToBoost(const Graph& graph) {
  std::vector<std::pair<NodeId, NodeId>> ends;
  std::vector<BoostArc> props;
  for (const ggk::Arc& a : graph.arcs()) {
    ends.emplace_back(a.tail, a.head);
    props.push_back({a.weight});
  }
  return BoostGraph(boost::edges_are_sorted, ends.begin(), ends.end(), props.begin(),
                    graph.num_nodes());
}

void BoostDijkstra(benchmark::State& state, const Instance* instance) {
  const BoostGraph g = ToBoost(instance->graph);
  const std::size_t n = instance->graph.num_nodes();
  std::vector<double> dist(n);
  std::vector<BoostGraph::vertex_descriptor> pred(n);
  std::size_t i = 0;
  for (auto _ : state) {
    boost::dijkstra_shortest_paths(g, instance->sources[i++ % instance->sources.size()],
                                   boost::weight_map(boost::get(&BoostArc::weight, g))
                                       .distance_map(boost::make_iterator_property_map(
                                           dist.begin(), boost::get(boost::vertex_index, g)))
                                       .predecessor_map(boost::make_iterator_property_map(
                                           pred.begin(), boost::get(boost::vertex_index, g))));
    benchmark::DoNotOptimize(dist.data());
  }
  state.counters["nodes"] = static_cast<double>(n);
}

void BoostBfs(benchmark::State& state, const Instance* instance) {
  const BoostGraph g = ToBoost(instance->graph);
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

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  // Instances live for the whole run; registration is cheap, graphs are built once here.
  static std::vector<std::unique_ptr<Instance>> instances;
  // 30 to 300 nodes locate the crossover of the naive O(n^2) engine.
  for (int size : {30, 100, 300, 1000, 10000, 100000, 1000000}) {
    for (bool unit : {true, false})
      instances.push_back(std::make_unique<Instance>(Grid(size, unit)));
  }
  instances.push_back(std::make_unique<Instance>(Knn()));
  for (NodeId n : {100u, 300u, 1000u, 3000u})
    instances.push_back(std::make_unique<Instance>(Dense(n)));

  const std::vector<ShortestPathAlgorithm> engines = {ShortestPathAlgorithm::kNaive,
                                                      ShortestPathAlgorithm::kBinaryHeap,
                                                      ShortestPathAlgorithm::kBinaryHeapLazy,
                                                      ShortestPathAlgorithm::kFibonacciHeap,
                                                      ShortestPathAlgorithm::kAlt,
                                                      ShortestPathAlgorithm::kBfs};
  for (const auto& instance : instances) {
    const Instance* in = instance.get();
    const bool unit = in->graph.has_unit_weights();
    for (ShortestPathAlgorithm e : engines) {
      if (e == ShortestPathAlgorithm::kBfs && !unit) continue;
      // Naive is O(n^2) per query: run it up to 1e5 nodes to show the crossover.
      if (e == ShortestPathAlgorithm::kNaive && in->graph.num_nodes() > 150000) continue;
      const std::string engine = ggk::ToString(e);
      if (e != ShortestPathAlgorithm::kAlt) {  // ALT's one-to-all is the binary heap
        benchmark::RegisterBenchmark(("BM_OneToAll_" + engine + "/" + in->name).c_str(), OneToAll,
                                     in, e)
            ->Unit(benchmark::kMillisecond);
      }
      if (e != ShortestPathAlgorithm::kNaive || in->graph.num_nodes() < 20000) {
        benchmark::RegisterBenchmark(("BM_PointToPoint_" + engine + "/" + in->name).c_str(),
                                     PointToPoint, in, e)
            ->Unit(benchmark::kMillisecond);
      }
    }
    benchmark::RegisterBenchmark(("BM_OneToAll_boost_dijkstra/" + in->name).c_str(), BoostDijkstra,
                                 in)
        ->Unit(benchmark::kMillisecond);
    if (unit) {
      benchmark::RegisterBenchmark(("BM_OneToAll_boost_bfs/" + in->name).c_str(), BoostBfs, in)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
