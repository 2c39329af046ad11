// ggk sp: shortest-path queries with any engine on a .gr or .mtx graph file.

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"
#include "ggk/graph/graph_file.h"
#include "ggk/graph/node_pairs.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk::cli {
namespace {

struct SpFlags {
  std::string graph;
  std::string engine = "binary";
  std::vector<std::uint64_t> sources;
  std::uint64_t num_sources = 0;
  std::string pairs;
  std::uint64_t random_pairs = 0;
  std::uint64_t seed = 1;
  int landmarks = 16;
  std::string landmark_strategy = "avoid";
  int threads = 1;
  std::string out;
  bool json = false;
  bool force = false;
};

void Run(const SpFlags& flags) {
  const int modes = (!flags.sources.empty()) + (flags.num_sources > 0) + (!flags.pairs.empty()) +
                    (flags.random_pairs > 0);
  if (modes > 1) {
    throw InvalidArgument(
        "give at most one of --sources, --num-sources, --pairs and --random-pairs");
  }
  Stopwatch started;
  const Graph graph = ReadGraphFile(flags.graph);
  const double load_ms = started.ElapsedMs();
  const NodeId n = graph.num_nodes();
  if (n == 0) throw InvalidArgument(fmt::format("{}: the graph has no nodes", flags.graph));

  if (flags.num_sources > n) {
    throw InvalidArgument(fmt::format(
        "--num-sources {} is more than the {} nodes of {} (each source is a distinct node)",
        flags.num_sources, n, flags.graph));
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (static_cast<unsigned>(flags.threads) > 4 * cores) {
    throw InvalidArgument(fmt::format(
        "--threads {} is more than 4 x the {} hardware threads of this machine (0 uses all)",
        flags.threads, cores));
  }
  ShortestPathEngine::Options options;
  options.algorithm = ShortestPathAlgorithmFromString(flags.engine);
  options.landmarks.num_landmarks = flags.landmarks;
  options.landmarks.strategy = LandmarkStrategyFromString(flags.landmark_strategy);
  options.landmarks.seed = flags.seed;
  options.num_threads = flags.threads;
  options.allow_slow = flags.force;
  started.Restart();
  const auto engine = ShortestPathEngine::Create(graph, options);
  const double preprocess_ms = started.ElapsedMs();

  const bool point_to_point = !flags.pairs.empty() || flags.random_pairs > 0;
  QueryStats stats;
  double checksum = 0.0;
  double query_ms = 0.0;
  std::size_t queries = 0;
  if (point_to_point) {
    std::vector<NodePair> pairs;
    if (!flags.pairs.empty()) {
      pairs = ReadNodePairs(flags.pairs, n);
    } else {
      Rng rng = Rng::ForStream(flags.seed, 0, StreamPurpose::kQueries);
      pairs = RandomNodePairs(flags.random_pairs, n, rng);
    }
    std::vector<double> distances(pairs.size());
    const auto query = engine->CreateQuery();
    started.Restart();
    for (std::size_t i = 0; i < pairs.size(); ++i)
      distances[i] = query->PointToPoint(pairs[i].first, pairs[i].second);
    query_ms = started.ElapsedMs();
    stats = query->stats();
    queries = pairs.size();
    for (double d : distances) {
      if (std::isfinite(d)) checksum += d;
    }
    if (!flags.out.empty()) {
      WriteFileAtomically(flags.out, [&](std::ostream& out) {
        out << "source,target,distance\n";
        for (std::size_t i = 0; i < pairs.size(); ++i) {
          out << fmt::format("{},{},{}\n", pairs[i].first, pairs[i].second, distances[i]);
        }
      });
    }
  } else {
    std::vector<NodeId> sources;
    if (!flags.sources.empty()) {
      for (std::uint64_t s : flags.sources) {
        if (s >= n)
          throw InvalidArgument(
              fmt::format("--sources: node {} is outside [0, {}) (ids are 0-based)", s, n));
        sources.push_back(static_cast<NodeId>(s));
      }
    } else {
      const std::uint64_t k = flags.num_sources > 0 ? flags.num_sources : 1;
      for (std::uint64_t i = 0; i < k; ++i) sources.push_back(static_cast<NodeId>(i * n / k));
    }
    started.Restart();
    const DistanceTable table = engine->ManyToAll(sources, &stats);
    query_ms = started.ElapsedMs();
    queries = sources.size();
    for (std::size_t i = 0; i < table.num_sources(); ++i) {
      for (double d : table.Row(i)) {
        if (std::isfinite(d)) checksum += d;
      }
    }
    if (!flags.out.empty()) {
      WriteFileAtomically(flags.out, [&](std::ostream& out) {
        out << "node";
        for (NodeId s : sources) out << ",d_" << s;
        out << '\n';
        fmt::memory_buffer line;
        for (NodeId v = 0; v < n; ++v) {
          line.clear();
          fmt::format_to(std::back_inserter(line), "{}", v);
          for (std::size_t i = 0; i < table.num_sources(); ++i)
            fmt::format_to(std::back_inserter(line), ",{}", table.at(i, v));
          line.push_back('\n');
          out.write(line.data(), static_cast<std::streamsize>(line.size()));
        }
      });
    }
  }
  const double mean_query_ms = queries > 0 ? query_ms / static_cast<double>(queries) : 0.0;
  const double mean_settled =
      queries > 0 ? static_cast<double>(stats.settled) / static_cast<double>(queries) : 0.0;
  if (flags.json) {
    nlohmann::json j = {{"graph", flags.graph},
                        {"seed", flags.seed},
                        {"threads", flags.threads},
                        {"nodes", n},
                        {"arcs", graph.num_arcs()},
                        {"engine", ToString(options.algorithm)},
                        {"queries", queries},
                        {"load_ms", load_ms},
                        {"preprocess_ms", preprocess_ms},
                        {"mean_query_ms", mean_query_ms},
                        {"mean_settled", mean_settled},
                        {"checksum", checksum}};
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format(
      "{}: {} nodes, {} arcs, engine {}\n"
      "{} {} queries{}\n"
      "load {:.3f} ms, preprocess {:.3f} ms, mean query {:.4f} ms\n"
      "mean settled {:.1f}, mean relaxed {:.1f}, pushes {}, decrease-keys {}\n"
      "checksum {:.17g}\n",
      flags.graph, n, graph.num_arcs(), ToString(options.algorithm), queries,
      point_to_point ? "point-to-point" : "one-to-all",
      point_to_point
          ? ""
          : fmt::format(" on {} thread(s)",
                        flags.threads == 0 ? std::string("all") : std::to_string(flags.threads)),
      load_ms, preprocess_ms, mean_query_ms, mean_settled,
      queries > 0 ? static_cast<double>(stats.relaxed) / static_cast<double>(queries) : 0.0,
      stats.pushes, stats.decrease_keys, checksum);
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
}

}  // namespace

void AddSpCommand(CLI::App& app) {
  auto flags = std::make_shared<SpFlags>();
  CLI::App* command =
      app.add_subcommand("sp", "Shortest-path queries on a graph file with any engine");
  command
      ->add_option("--graph", flags->graph,
                   "Graph file: FILE.gr (DIMACS) or FILE.mtx (Matrix Market)")
      ->required();
  command
      ->add_option("--engine", flags->engine,
                   "Engine: naive, binary, binary-lazy, fibonacci, alt, bfs")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kShortestPathAlgorithmNames)));
  command->add_option("--sources", flags->sources, "One-to-all sources, 0-based, comma separated")
      ->delimiter(',');
  command
      ->add_option("--num-sources", flags->num_sources,
                   "K one-to-all sources k*n/K for k = 0..K-1 (default 1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--pairs", flags->pairs,
                      "File of 's t' pairs (0-based) for point-to-point queries");
  command
      ->add_option("--random-pairs", flags->random_pairs, "N uniformly random point-to-point pairs")
      ->check(CLI::PositiveNumber);
  AddSeedOption(command, flags->seed, "Seed of random pairs and landmark selection");
  command->add_option("--landmarks", flags->landmarks, "ALT: number of landmarks, 1..64")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  command
      ->add_option("--landmark-strategy", flags->landmark_strategy,
                   "ALT: random, farthest or avoid")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kLandmarkStrategyNames)));
  command->add_option("--threads", flags->threads, "Threads for one-to-all sources (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option(
      "--out", flags->out,
      "CSV of distances: node,d_<source>... (one-to-all) or source,target,distance");
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->add_flag("--force", flags->force,
                    "Run the naive engine even on graphs where it takes minutes");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
