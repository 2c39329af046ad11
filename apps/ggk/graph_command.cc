// ggk graph: the graph that a sample file induces on a domain, written as .mtx or .gr.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/error.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/graph/graph_file.h"
#include "ggk/graph/knn_graph.h"
#include "ggk/graph/sample_graph.h"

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
  std::string weights = "unit";
  bool directed = false;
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

void Run(const GraphFlags& flags) {
  const int inputs = (!flags.domain.spec.empty()) + (!flags.random_grid.empty()) + (flags.knn > 0);
  if (inputs != 1) {
    throw InvalidArgument(
        "give exactly one input: --domain with --samples, --random-grid WxH, or --knn N");
  }
  if (flags.domain.spec.empty()) {
    const Graph graph = GenerateGraph(flags);
    WriteGraphFile(graph, flags.out);
    std::cout << fmt::format("generated {} nodes, {} arcs\nwrote {}\n", graph.num_nodes(),
                             graph.num_arcs(), flags.out);
    return;
  }
  if (flags.samples.empty()) throw InvalidArgument("--domain needs --samples FILE.csv");
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const SampleSet samples =
      SampleSet::ReadCsv(flags.samples, domain.get(), !flags.samples_unchecked);
  SampleGraphOptions options;
  options.weights = EdgeWeightsFromString(flags.weights);
  options.directed = flags.directed;
  const Graph graph = BuildSampleGraph(samples, *domain, options);
  WriteGraphFile(graph, flags.out);
  std::size_t isolated = 0;
  for (NodeId u = 0; u < graph.num_nodes(); ++u) isolated += graph.degree(u) == 0 ? 1 : 0;
  if (flags.json) {
    nlohmann::json j{{"nodes", graph.num_nodes()},    {"arcs", graph.num_arcs()},
                     {"isolated_nodes", isolated},    {"samples", samples.size()},
                     {"samples_file", flags.samples}, {"weights", flags.weights},
                     {"directed", flags.directed},    {"out", flags.out}};
    flags.domain.Record(*domain, j);
    std::cout << j.dump() << '\n';
  } else {
    std::cout << fmt::format(
        "{} samples -> {} nodes ({} isolated), {} arcs, {} weights, {}\nwrote {}\n", samples.size(),
        graph.num_nodes(), isolated, graph.num_arcs(), flags.weights,
        flags.directed ? "directed" : "undirected", flags.out);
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
  command->add_option("--out", flags->out, "Output graph: FILE.mtx or FILE.gr")->required();
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
