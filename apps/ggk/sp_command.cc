// ggk sp: shortest-path queries with any engine on a .gr or .mtx graph file.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/memory_estimate.h"
#include "ggk/core/parallel_for.h"
#include "ggk/core/stopwatch.h"
#include "ggk/graph/graph_file.h"
#include "ggk/graph/node_pairs.h"
#include "ggk/graph/shortest_path_engine.h"
#include "ggk/graph/shortest_path_tree.h"
#include "ggk/validation/statistics.h"

namespace ggk::cli {
namespace {

struct SpFlags {
  std::string graph;
  std::string engine = "binary";
  std::vector<std::string> compare;
  std::vector<std::uint64_t> sources;
  std::uint64_t num_sources = 0;
  std::string pairs;
  std::uint64_t random_pairs = 0;
  std::uint64_t seed = 1;
  int landmarks = 16;
  std::string landmark_strategy = "avoid";
  int threads = 1;
  int repetitions = 1;
  int warmup = 0;
  std::string out;
  std::string paths;
  bool json = false;
  bool force = false;
};

// One engine's measurements over the measured repetitions.
struct EngineRun {
  std::unique_ptr<const ShortestPathEngine> engine;
  double preprocess_ms = 0.0;
  std::vector<double> query_ms;   // every measured query
  std::vector<double> wall_ms;    // every measured repetition (the whole batch)
  QueryStats stats;               // summed over the measured repetitions
  std::vector<double> distances;  // the first measured repetition's answers
};

// The queries of one run: one-to-all sources, or point-to-point pairs.
struct Queries {
  bool point_to_point = false;
  std::vector<NodeId> sources;
  std::vector<NodePair> pairs;
  std::size_t size() const { return point_to_point ? pairs.size() : sources.size(); }
};

// One batch of queries on `threads` threads (ParallelFor chunks, each with its own query object);
// every query timed on its own. Distances land in `distances` (sources x n, or one per pair), the
// same for every thread count.
void RunBatch(const ShortestPathEngine& engine, const Queries& q, int threads, NodeId n,
              std::vector<double>* query_ms, double* wall_ms, QueryStats* stats,
              std::vector<double>* distances) {
  const std::size_t k = q.size();
  distances->assign(q.point_to_point ? k : k * static_cast<std::size_t>(n), 0.0);
  std::vector<double> times(k, 0.0);
  std::mutex mutex;
  const Stopwatch wall;
  if (!q.point_to_point && engine.batches_sources()) {
    // multi-bfs answers its sources together: each query is charged the batch's mean.
    const DistanceTable table = engine.ManyToAll(q.sources, stats);
    *wall_ms = wall.ElapsedMs();
    for (std::size_t i = 0; i < k; ++i) {
      const auto row = table.Row(i);
      std::copy(row.begin(), row.end(), distances->begin() + static_cast<std::ptrdiff_t>(i * n));
    }
    query_ms->insert(query_ms->end(), k, *wall_ms / static_cast<double>(k));
    return;
  }
  ParallelFor(
      k, threads,
      [&](std::size_t begin, std::size_t end) {
        const auto query = engine.CreateQuery();
        for (std::size_t i = begin; i < end; ++i) {
          const Stopwatch watch;
          if (q.point_to_point) {
            (*distances)[i] = query->PointToPoint(q.pairs[i].first, q.pairs[i].second);
          } else {
            query->OneToAll(q.sources[i], std::span<double>(distances->data() + i * n, n));
          }
          times[i] = watch.ElapsedMs();
        }
        std::lock_guard<std::mutex> lock(mutex);
        *stats += query->stats();
      },
      /*min_chunk=*/1);
  *wall_ms = wall.ElapsedMs();
  query_ms->insert(query_ms->end(), times.begin(), times.end());
}

// Statistics of the measured query times (validation/statistics.h); 0 when nothing was timed.
double QueryPercentile(const std::vector<double>& ms, double q) {
  return ms.empty() ? 0.0 : Percentile(ms, q);
}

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
  // The engines: --compare's list (in its order, each once) or --engine.
  std::vector<ShortestPathAlgorithm> algorithms;
  for (const std::string& name :
       flags.compare.empty() ? std::vector<std::string>{flags.engine} : flags.compare) {
    const ShortestPathAlgorithm a = ShortestPathAlgorithmFromString(name);
    if (std::find(algorithms.begin(), algorithms.end(), a) != algorithms.end())
      throw InvalidArgument(fmt::format("--compare names engine '{}' twice", name));
    algorithms.push_back(a);
  }
  Queries q;
  q.point_to_point = !flags.pairs.empty() || flags.random_pairs > 0;
  const double engines = static_cast<double>(algorithms.size());
  if (q.point_to_point) {
    if (!flags.pairs.empty()) {
      q.pairs = ReadNodePairs(flags.pairs, n);
    } else {
      // The pairs and every engine's answers (and the reference's), before any is drawn.
      MemoryEstimate()
          .Add("the pairs", static_cast<double>(flags.random_pairs), sizeof(NodePair))
          .Add("the answers", static_cast<double>(flags.random_pairs) * (engines + 1),
               sizeof(double))
          .Check(fmt::format("--random-pairs {}", flags.random_pairs));
      Rng rng = Rng::ForStream(flags.seed, 0, StreamPurpose::kQueries);
      q.pairs = RandomNodePairs(flags.random_pairs, n, rng);
    }
  } else if (!flags.sources.empty()) {
    for (std::uint64_t s : flags.sources) {
      if (s >= n)
        throw InvalidArgument(
            fmt::format("--sources: node {} is outside [0, {}) (ids are 0-based)", s, n));
      q.sources.push_back(static_cast<NodeId>(s));
    }
  } else {
    const std::uint64_t k = flags.num_sources > 0 ? flags.num_sources : 1;
    for (std::uint64_t i = 0; i < k; ++i) q.sources.push_back(static_cast<NodeId>(i * n / k));
  }
  // Every one-to-all answer is kept per engine for the agreement check and the outputs.
  if (!q.point_to_point) {
    MemoryEstimate()
        .Add("the distance rows", static_cast<double>(q.sources.size()) * (engines + 1),
             static_cast<double>(n) * sizeof(double))
        .Check(fmt::format("{} one-to-all distance rows of {} nodes for {} engine(s)",
                           q.sources.size(), n, algorithms.size()));
  }
  ShortestPathEngine::Options options;
  options.landmarks.num_landmarks = flags.landmarks;
  options.landmarks.strategy = LandmarkStrategyFromString(flags.landmark_strategy);
  options.landmarks.seed = flags.seed;
  options.num_threads = flags.threads;
  options.allow_slow = flags.force;
  std::vector<EngineRun> runs(algorithms.size());
  for (std::size_t e = 0; e < algorithms.size(); ++e) {
    options.algorithm = algorithms[e];
    started.Restart();
    runs[e].engine = ShortestPathEngine::Create(graph, options);
    runs[e].preprocess_ms = started.ElapsedMs();  // landmarks and the like, apart from queries
  }
  // Warm-up rounds, then measured ones; the engines alternate within every round.
  std::vector<double> scratch;
  for (int round = 0; round < flags.warmup + flags.repetitions; ++round) {
    const bool measured = round >= flags.warmup;
    for (EngineRun& run : runs) {
      std::vector<double> times;
      double wall = 0.0;
      QueryStats stats;
      const bool keep = measured && run.distances.empty();
      RunBatch(*run.engine, q, flags.threads, n, &times, &wall, &stats,
               keep ? &run.distances : &scratch);
      if (!measured) continue;
      run.query_ms.insert(run.query_ms.end(), times.begin(), times.end());
      run.wall_ms.push_back(wall);
      run.stats += stats;
    }
  }
  // All engines must give identical distances (they are tested to); say where they do not.
  for (std::size_t e = 1; e < runs.size(); ++e) {
    const auto& a = runs.front().distances;
    const auto& b = runs[e].distances;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] != b[i] && !(std::isinf(a[i]) && std::isinf(b[i]))) {
        throw InternalError(fmt::format("engines {} and {} disagree at answer {}: {} against {}",
                                        ToString(algorithms.front()), ToString(algorithms[e]), i,
                                        a[i], b[i]));
      }
    }
  }
  double checksum = 0.0;
  for (double d : runs.front().distances) {
    if (std::isfinite(d)) checksum += d;
  }
  const std::vector<double>& answers = runs.front().distances;
  if (!flags.out.empty()) {
    WriteFileAtomically(flags.out, [&](std::ostream& out) {
      if (q.point_to_point) {
        out << "source,target,distance\n";
        for (std::size_t i = 0; i < q.pairs.size(); ++i)
          out << fmt::format("{},{},{}\n", q.pairs[i].first, q.pairs[i].second, answers[i]);
        return;
      }
      out << "node";
      for (NodeId s : q.sources) out << ",d_" << s;
      out << '\n';
      fmt::memory_buffer line;
      for (NodeId v = 0; v < n; ++v) {
        line.clear();
        fmt::format_to(std::back_inserter(line), "{}", v);
        for (std::size_t i = 0; i < q.sources.size(); ++i)
          fmt::format_to(std::back_inserter(line), ",{}", answers[i * n + v]);
        line.push_back('\n');
        out.write(line.data(), static_cast<std::streamsize>(line.size()));
      }
    });
  }
  if (!flags.paths.empty()) {
    // Routes from the distances (shortest_path_tree.h); point-to-point pairs take one
    // one-to-all search from their source with the first engine.
    WriteFileAtomically(flags.paths, [&](std::ostream& out) {
      if (!q.point_to_point) {
        out << "node";
        for (NodeId s : q.sources) out << ",pred_" << s;
        out << '\n';
        std::vector<std::vector<NodeId>> trees;
        for (std::size_t i = 0; i < q.sources.size(); ++i) {
          trees.push_back(TreeFromDistances(
              graph, std::span<const double>(answers.data() + i * n, n), q.sources[i]));
        }
        for (NodeId v = 0; v < n; ++v) {
          out << v;
          for (const auto& tree : trees) {
            out << ',';
            if (tree[v] == kNoNode) {
              out << -1;
            } else {
              out << tree[v];
            }
          }
          out << '\n';
        }
        return;
      }
      out << "source,target,distance,path\n";
      const auto query = runs.front().engine->CreateQuery();
      std::vector<double> from(n);
      for (std::size_t i = 0; i < q.pairs.size(); ++i) {
        const auto [s, t] = q.pairs[i];
        query->OneToAll(s, from);
        const std::vector<NodeId> path = PathTo(TreeFromDistances(graph, from, s), s, t);
        std::string nodes;
        for (NodeId v : path) {
          if (!nodes.empty()) nodes += ' ';
          nodes += std::to_string(v);
        }
        out << fmt::format("{},{},{},{}\n", s, t, answers[i], nodes);
      }
    });
  }
  const std::size_t queries = q.size();
  const auto per_query = [&](std::uint64_t total, const EngineRun& r) {
    return r.query_ms.empty() ? 0.0
                              : static_cast<double>(total) / static_cast<double>(r.query_ms.size());
  };
  const auto describe = [&](const EngineRun& r, ShortestPathAlgorithm a) {
    const double wall = Mean(r.wall_ms);
    nlohmann::json j = {
        {"graph", flags.graph},
        {"nodes", n},
        {"arcs", graph.num_arcs()},
        {"engine", ToString(a)},
        {"engine_options",
         {{"landmarks", flags.landmarks},
          {"landmark_strategy", flags.landmark_strategy},
          {"seed", flags.seed},
          {"force", flags.force}}},
        {"mode", q.point_to_point ? "point-to-point" : "one-to-all"},
        {"threads", flags.threads},
        {"seed", flags.seed},
        {"queries", queries},
        {"repetitions", flags.repetitions},
        {"warmup", flags.warmup},
        {"load_ms", load_ms},
        {"preprocess_ms", r.preprocess_ms},
        {"min_query_ms", QueryPercentile(r.query_ms, 0.0)},
        {"median_query_ms", QueryPercentile(r.query_ms, 0.5)},
        {"mean_query_ms", Mean(r.query_ms)},
        {"max_query_ms", QueryPercentile(r.query_ms, 1.0)},
        {"wall_ms", wall},
        {"queries_per_second", wall > 0 ? 1e3 * static_cast<double>(queries) / wall : 0.0},
        {"mean_settled", per_query(r.stats.settled, r)},
        {"total_settled", r.stats.settled},
        {"mean_relaxed", per_query(r.stats.relaxed, r)},
        {"total_relaxed", r.stats.relaxed},
        {"mean_pushes", per_query(r.stats.pushes, r)},
        {"total_pushes", r.stats.pushes},
        {"mean_decrease_keys", per_query(r.stats.decrease_keys, r)},
        {"total_decrease_keys", r.stats.decrease_keys},
        {"checksum", checksum}};
    if (q.point_to_point) {
      j["pairs_file"] = flags.pairs.empty() ? nlohmann::json() : nlohmann::json(flags.pairs);
    } else {
      j["sources"] = q.sources;
    }
    return j;
  };
  if (flags.json) {
    if (flags.compare.empty()) {
      std::cout << describe(runs.front(), algorithms.front()).dump() << '\n';
    } else {
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t e = 0; e < runs.size(); ++e)
        list.push_back(describe(runs[e], algorithms[e]));
      std::cout << list.dump() << '\n';
    }
    return;
  }
  std::cout << fmt::format(
      "{}: {} nodes, {} arcs; {} {} queries on {} thread(s), {} repetition(s) after {} warm-up; "
      "load {:.3f} ms\n",
      flags.graph, n, graph.num_arcs(), queries, q.point_to_point ? "point-to-point" : "one-to-all",
      flags.threads == 0 ? std::string("all") : std::to_string(flags.threads), flags.repetitions,
      flags.warmup, load_ms);
  std::cout << fmt::format(
      "{:<12} {:>13} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>13} {:>13} {:>12} {:>13}\n",
      "engine", "preprocess ms", "min ms", "median ms", "mean ms", "max ms", "wall ms", "queries/s",
      "mean settled", "mean relaxed", "mean pushes", "mean decr-keys");
  for (std::size_t e = 0; e < runs.size(); ++e) {
    const nlohmann::json j = describe(runs[e], algorithms[e]);
    std::cout << fmt::format(
        "{:<12} {:>13.3f} {:>12.4f} {:>12.4f} {:>12.4f} {:>12.4f} {:>12.3f} {:>12.1f} {:>13.1f} "
        "{:>13.1f} {:>12.1f} {:>13.1f}\n",
        ToString(algorithms[e]), j["preprocess_ms"].get<double>(), j["min_query_ms"].get<double>(),
        j["median_query_ms"].get<double>(), j["mean_query_ms"].get<double>(),
        j["max_query_ms"].get<double>(), j["wall_ms"].get<double>(),
        j["queries_per_second"].get<double>(), j["mean_settled"].get<double>(),
        j["mean_relaxed"].get<double>(), j["mean_pushes"].get<double>(),
        j["mean_decrease_keys"].get<double>());
  }
  std::cout << fmt::format("checksum {:.17g}{}\n", checksum,
                           runs.size() > 1 ? " (every engine gave the same distances)" : "");
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  if (!flags.paths.empty()) std::cout << "wrote " << flags.paths << '\n';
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
                   "Engine: naive, binary, binary-lazy, fibonacci, alt, bfs, multi-bfs (sources in "
                   "batches of 64), "
                   "radix (integer weights), "
                   "bidirectional, bidirectional-alt (point-to-point)")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kShortestPathAlgorithmNames)));
  command
      ->add_option("--compare", flags->compare,
                   "Several engines on the same queries, alternating in every repetition, in one "
                   "table (and one JSON array): binary,binary-lazy,fibonacci,alt,bfs,...")
      ->delimiter(',')
      ->check(CLI::IsMember(EnumNames(kShortestPathAlgorithmNames)));
  command
      ->add_option("--repetitions", flags->repetitions,
                   "Measured rounds of the whole query batch (statistics over every query)")
      ->capture_default_str()
      ->check(Between(1, 100000));
  command->add_option("--warmup", flags->warmup, "Unmeasured rounds before the measured ones")
      ->capture_default_str()
      ->check(Between(0, 100000));
  command->add_option("--sources", flags->sources, "One-to-all sources, 0-based, comma separated")
      ->delimiter(',');
  command
      ->add_option("--num-sources", flags->num_sources,
                   "K one-to-all sources k*n/K for k = 0..K-1 (default 1)")
      ->check(AtLeast(1));
  command->add_option("--pairs", flags->pairs,
                      "File of 's t' pairs (0-based) for point-to-point queries");
  command
      ->add_option("--random-pairs", flags->random_pairs, "N uniformly random point-to-point pairs")
      ->check(AtLeast(1));
  AddSeedOption(command, flags->seed, "Seed of random pairs and landmark selection");
  command->add_option("--landmarks", flags->landmarks, "ALT: number of landmarks, 1..64")
      ->capture_default_str()
      ->check(Between(1, 64));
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
  command->add_option("--paths", flags->paths,
                      "CSV of routes: node,pred_<source>... (one-to-all; -1 for the source and "
                      "unreached nodes) or source,target,distance,path (point-to-point)");
  command->add_flag("--json", flags->json,
                    "Print the summary as one JSON object (with --compare: one array)");
  command->add_flag("--force", flags->force,
                    "Run the naive engine even on graphs where it takes minutes");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
