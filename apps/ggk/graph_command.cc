// ggk graph: the graph that a sample file induces on a domain, written as .mtx or .gr.

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/edge_support.h"
#include "ggk/graph/graph_file.h"
#include "ggk/graph/knn_graph.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/validation/continuous_trial.h"

namespace ggk::cli {
namespace {

struct GraphFlags {
  DomainFlags domain;
  std::string random_grid;
  double wall_probability = 0.2;
  std::string grid_weights = "unit";
  int knn = 0;
  int dimension = 8;
  int k = 8;
  std::uint64_t seed = 1;
  std::string samples;
  bool samples_unchecked = false;
  std::string continuous_samples;
  std::string discretize = "som";
  std::string weights = "unit";
  std::string graph_method = "naive";
  bool directed = false;
  std::string diagnose;
  double horizon = 32.0;
  std::string out;
  bool json = false;
};

// The benchmark graphs of docs/graph.md, so that other tools can run on the same files.
Graph GenerateGraph(const GraphFlags& flags) {
  if (!flags.random_grid.empty()) {
    RandomGridGraphOptions options;
    std::tie(options.maze.width, options.maze.height) =
        ParseWidthByHeight("--random-grid", flags.random_grid, 2, 1'000'000);
    options.maze.wall_probability = flags.wall_probability;
    options.maze.seed = flags.seed;
    options.weights =
        flags.grid_weights == "unit" ? GridWeights::kUnit : GridWeights::kRandomInteger;
    return GenerateRandomGridGraph(options);
  }
  KnnGraphOptions options;
  options.num_points = flags.knn;
  options.dimension = flags.dimension;
  options.k = flags.k;
  options.seed = flags.seed;
  return GenerateKnnGraph(options);
}

// What a suspected short-cut is in the printed summary: fewer than kSupportedCount transitions and
// a supported score above this (prune's defaults).
constexpr int kRareCount = kSupportedCount;
constexpr double kShortcutScore = 3.0;

// The per-edge diagnostics of --diagnose: every edge of the naive graph with its support, its
// short-cut score (the naive graph without it) and supported score (the well-supported edges'
// graph), whether `kept` keeps it, and both ends' coordinates (for plots over the maze). Returns
// the printed summary's numbers in `j`.
void Diagnose(const GraphFlags& flags, const Domain& domain, const SampleSet& samples,
              const SampleGraphOptions& options, const Graph& kept, nlohmann::json& j) {
  std::vector<EdgeSupport> edges =
      SampleEdges(samples, domain, options.weights == EdgeWeights::kEuclidean);
  const NodeId n = domain.num_states();
  const std::vector<double> naive = ShortcutScores(EdgeGraph(n, edges), edges, flags.horizon);
  const std::vector<double> supported =
      ShortcutScores(EdgeGraph(n, edges, kSupportedCount), edges, flags.horizon);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    edges[i].shortcut_score = naive[i];
    edges[i].supported_score = supported[i];
  }
  const auto in_kept = [&](const EdgeSupport& e) {
    const auto heads = kept.Neighbors(e.u);
    return std::binary_search(heads.begin(), heads.end(), e.v) ||
           std::binary_search(kept.Neighbors(e.v).begin(), kept.Neighbors(e.v).end(), e.u);
  };
  std::vector<std::string> names = domain.CoordinateNames();
  std::string coordinates;
  for (const char* end : {"u", "v"}) {
    for (const std::string& name : names) coordinates += fmt::format(",{}_{}", end, name);
  }
  int single = 0;
  int rare = 0;
  int suspected = 0;
  int removed = 0;
  WriteFileAtomically(flags.diagnose, [&](std::ostream& o) {
    o << "u,v,count_uv,count_vu,count,share,weight,shortcut_score,supported_score,kept"
      << coordinates << "\n";
    for (const EdgeSupport& e : edges) {
      const bool keep = in_kept(e);
      single += e.count() == 1 ? 1 : 0;
      rare += e.count() < kRareCount ? 1 : 0;
      suspected += e.count() < kRareCount && e.supported_score > kShortcutScore ? 1 : 0;
      removed += keep ? 0 : 1;
      o << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", e.u, e.v, e.count_uv, e.count_vu,
                       e.count(), e.share, e.weight, e.shortcut_score, e.supported_score,
                       keep ? 1 : 0, domain.CoordinateFields(static_cast<StateId>(e.u)),
                       domain.CoordinateFields(static_cast<StateId>(e.v)));
    }
  });
  j["diagnose"] = {{"file", flags.diagnose},
                   {"edges", edges.size()},
                   {"single_transition_edges", single},
                   {"rare_edges", rare},
                   {"rare_below", kRareCount},
                   {"suspected_shortcuts", suspected},
                   {"supported_score_above", kShortcutScore},
                   {"horizon", flags.horizon},
                   {"removed_by_method", removed}};
}

// Continuous samples: the unit graph of a discretisation, naive or with straddling units split;
// --diagnose writes one row per unit (its parent unit, whether a split made it, its degree and
// vector) and the summary lists every split with its plane.
void RunContinuous(const GraphFlags& flags) {
  const GraphMethod method = GraphMethod::Parse(flags.graph_method);
  if (method.kind != GraphMethod::Kind::kNaive && method.kind != GraphMethod::Kind::kSplit) {
    throw InvalidArgument(
        fmt::format("--graph-method {}: continuous states' unit graphs take naive or split",
                    flags.graph_method));
  }
  if (flags.out.empty() && flags.diagnose.empty())
    throw InvalidArgument("give --out FILE.mtx or .gr, --diagnose FILE.csv, or both");
  const ContinuousSampleSet samples = ContinuousSampleSet::ReadCsv(flags.continuous_samples);
  DiscretizationOptions discretization = DiscretizationFromString(flags.discretize);
  discretization.seed = flags.seed;
  // The diagnosis looks for straddling units whatever the method; the graph written is the
  // method's.
  const bool split = method.kind == GraphMethod::Kind::kSplit;
  const UnitGraph splitted = BuildUnitGraphOf(samples, discretization, true);
  std::optional<UnitGraph> naive;
  if (!split) naive = BuildUnitGraphOf(samples, discretization, false);
  const UnitGraph& chosen = split ? splitted : *naive;
  if (!flags.out.empty()) WriteGraphFile(chosen.graph, flags.out);
  nlohmann::json j{{"samples", samples.size()},
                   {"samples_file", flags.continuous_samples},
                   {"discretize", flags.discretize},
                   {"graph_method", method.ToString()},
                   {"units", chosen.discretization.units.rows()},
                   {"edges", chosen.edges.size()},
                   {"components", chosen.components},
                   {"out", flags.out.empty() ? nlohmann::json() : nlohmann::json(flags.out)}};
  nlohmann::json splits = nlohmann::json::array();
  for (const SplitRecord& r : splitted.split_records) {
    splits.push_back(
        {{"unit", r.unit},
         {"normal", std::vector<double>(r.normal.data(), r.normal.data() + r.normal.size())},
         {"offset", r.offset},
         {"near_transitions", r.near},
         {"states_below", r.below},
         {"states_above", r.above}});
  }
  j["straddling_units"] = splits;
  if (!flags.diagnose.empty()) {
    const PointIndex::PointMatrix& units = chosen.discretization.units;
    // A unit came from a split when its parent unit has more than one part.
    std::vector<int> parts(static_cast<std::size_t>(units.rows() - chosen.splits), 0);
    for (int parent : chosen.parent) ++parts[static_cast<std::size_t>(parent)];
    WriteFileAtomically(flags.diagnose, [&](std::ostream& o) {
      o << "unit,parent,from_split,degree";
      for (Eigen::Index c = 0; c < units.cols(); ++c) o << ",s" << c;
      o << '\n';
      for (Eigen::Index u = 0; u < units.rows(); ++u) {
        const int parent = chosen.parent.empty() ? static_cast<int>(u)
                                                 : chosen.parent[static_cast<std::size_t>(u)];
        const bool part = !chosen.parent.empty() && parts[static_cast<std::size_t>(parent)] > 1;
        o << fmt::format("{},{},{},{}", u, parent, part ? 1 : 0,
                         chosen.graph.degree(static_cast<NodeId>(u)));
        for (Eigen::Index c = 0; c < units.cols(); ++c) o << fmt::format(",{}", units(u, c));
        o << '\n';
      }
    });
    j["diagnose"] = flags.diagnose;
  }
  if (flags.json) {
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format(
      "{} samples -> {} units ({}), {} edges, {} component(s), {}\n{} straddling unit(s) split\n",
      samples.size(), chosen.discretization.units.rows(), flags.discretize, chosen.edges.size(),
      chosen.components, method.ToString(), splitted.splits);
  for (const SplitRecord& r : splitted.split_records) {
    std::cout << fmt::format(
        "  unit {}: plane {:.4g} . s = {:.4g}, {} transitions near it, none "
        "crossing; {} states below, {} above\n",
        r.unit, fmt::join(r.normal.data(), r.normal.data() + r.normal.size(), " "), r.offset,
        r.near, r.below, r.above);
  }
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  if (!flags.diagnose.empty()) std::cout << "wrote " << flags.diagnose << '\n';
}

void Run(const GraphFlags& flags) {
  if (!flags.continuous_samples.empty()) {
    if (!flags.domain.spec.empty() || !flags.samples.empty() || !flags.random_grid.empty() ||
        flags.knn > 0) {
      throw InvalidArgument(
          "--continuous-samples is an input of its own: drop --domain, --samples, "
          "--random-grid and --knn");
    }
    RunContinuous(flags);
    return;
  }
  const int inputs = (!flags.domain.spec.empty()) + (!flags.random_grid.empty()) + (flags.knn > 0);
  if (inputs != 1) {
    throw InvalidArgument(
        "give exactly one input: --domain with --samples, --continuous-samples, --random-grid "
        "WxH, or --knn N");
  }
  if (flags.domain.spec.empty()) {
    if (!flags.diagnose.empty() || flags.graph_method != "naive")
      throw InvalidArgument("--diagnose and --graph-method need --domain with --samples");
    if (flags.out.empty()) throw InvalidArgument("a generated graph needs --out FILE.mtx or .gr");
    const Graph graph = GenerateGraph(flags);
    WriteGraphFile(graph, flags.out);
    std::cout << fmt::format("generated {} nodes, {} arcs\nwrote {}\n", graph.num_nodes(),
                             graph.num_arcs(), flags.out);
    return;
  }
  if (flags.samples.empty()) throw InvalidArgument("--domain needs --samples FILE.csv");
  if (flags.out.empty() && flags.diagnose.empty())
    throw InvalidArgument("give --out FILE.mtx or .gr, --diagnose FILE.csv, or both");
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const SampleSet samples =
      SampleSet::ReadCsv(flags.samples, domain.get(), !flags.samples_unchecked);
  SampleGraphOptions options;
  options.weights = EdgeWeightsFromString(flags.weights);
  options.directed = flags.directed;
  options.method = GraphMethod::Parse(flags.graph_method);
  const Graph graph = BuildSampleGraph(samples, *domain, options);
  if (!flags.out.empty()) WriteGraphFile(graph, flags.out);
  std::size_t isolated = 0;
  for (NodeId u = 0; u < graph.num_nodes(); ++u) isolated += graph.degree(u) == 0 ? 1 : 0;
  nlohmann::json j{{"nodes", graph.num_nodes()},
                   {"arcs", graph.num_arcs()},
                   {"isolated_nodes", isolated},
                   {"samples", samples.size()},
                   {"samples_file", flags.samples},
                   {"weights", flags.weights},
                   {"graph_method", options.method.ToString()},
                   {"directed", flags.directed},
                   {"out", flags.out.empty() ? nlohmann::json() : nlohmann::json(flags.out)}};
  if (!flags.diagnose.empty()) Diagnose(flags, *domain, samples, options, graph, j);
  if (flags.json) {
    flags.domain.Record(*domain, j);
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format("{} samples -> {} nodes ({} isolated), {} arcs, {} weights, {}, {}\n",
                           samples.size(), graph.num_nodes(), isolated, graph.num_arcs(),
                           flags.weights, flags.directed ? "directed" : "undirected",
                           options.method.ToString());
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  if (!flags.diagnose.empty()) {
    const nlohmann::json& d = j["diagnose"];
    std::cout << fmt::format(
        "{} edges: {} from a single transition, {} from fewer than {}; {} suspected short-cuts "
        "(fewer than {} transitions, ends more than {} apart through the well-supported edges); "
        "{} removed by {}\nwrote {}\n",
        d["edges"].get<std::size_t>(), d["single_transition_edges"].get<int>(),
        d["rare_edges"].get<int>(), kRareCount, d["suspected_shortcuts"].get<int>(), kRareCount,
        kShortcutScore, d["removed_by_method"].get<int>(), options.method.ToString(),
        flags.diagnose);
  }
}

}  // namespace

void AddGraphCommand(CLI::App& app) {
  auto flags = std::make_shared<GraphFlags>();
  CLI::App* command =
      app.add_subcommand("graph", "Build the graph a sample file induces (paper section 3.2)");
  command->add_option("--domain", flags->domain.spec,
                      "Domain of the samples: maze:PATH or arm:PATH");
  command
      ->add_option("--goal", flags->domain.goal,
                   "Goal convention of the domain: absorbing or continuing")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kGoalConventionNames)));
  command->add_option("--samples", flags->samples, "Sample CSV (s,a,r,s_next,absorbing)");
  command->add_option("--continuous-samples", flags->continuous_samples,
                      "Instead: continuous samples (s0..,a,r,t0..,terminal): their unit graph; "
                      "--graph-method naive or split, --diagnose lists the straddling units");
  command
      ->add_option("--discretize", flags->discretize,
                   "Continuous samples: som (5 sqrt(n) units), som:ROWSxCOLUMNS or kmeans:K")
      ->capture_default_str();
  command->add_flag("--samples-unchecked", flags->samples_unchecked,
                    "Do not check that the domain can make each sampled transition");
  command->add_option("--random-grid", flags->random_grid,
                      "Instead: a random grid maze WIDTHxHEIGHT (largest component, 4-neighbour)");
  command
      ->add_option("--wall-probability", flags->wall_probability, "Random grid: wall probability")
      ->capture_default_str()
      ->check(Between(0.0, 0.9));
  command
      ->add_option("--grid-weights", flags->grid_weights,
                   "Random grid: unit or random (integers 1..100)")
      ->capture_default_str()
      ->check(CLI::IsMember({"unit", "random"}));
  command
      ->add_option("--knn", flags->knn, "Instead: a k-nearest-neighbour graph of N random points")
      ->check(AtLeast(1));
  command->add_option("--dimension", flags->dimension, "kNN: dimension of the points")
      ->capture_default_str();
  command->add_option("--k", flags->k, "kNN: neighbours per point")->capture_default_str();
  AddSeedOption(command, flags->seed, "Seed of generated graphs");
  command->add_option("--weights", flags->weights, "Edge weights: unit or euclidean")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kEdgeWeightsNames)));
  command->add_flag("--directed", flags->directed,
                    "Keep only observed directions (default: undirected)");
  command
      ->add_option("--graph-method", flags->graph_method,
                   "How the sample graph is built: naive (every observed transition), "
                   "min-count:K, min-share:Q, neg-log-p or prune:R[:K] (docs/robust-graphs.md)")
      ->capture_default_str();
  command->add_option("--diagnose", flags->diagnose,
                      "Write every edge of the naive sample graph with its transitions, share, "
                      "short-cut score and whether --graph-method keeps it (CSV), and print a "
                      "summary");
  command
      ->add_option("--horizon", flags->horizon,
                   "--diagnose: short-cut scores above this are written as inf (the search "
                   "stops there)")
      ->capture_default_str()
      ->check(Between(1.0, 1e6));
  command->add_option("--out", flags->out, "Output graph: FILE.mtx or FILE.gr");
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
