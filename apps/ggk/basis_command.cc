// ggk basis: build one basis family on the sample graph of a domain and write it per state.

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/bases/state_basis_factory.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"
#include "ggk/graph/sample_graph.h"
#include "progress_lines.h"

namespace ggk::cli {
namespace {

std::vector<std::string> WithAuto(std::vector<std::string> names) {
  names.insert(names.begin(), "auto");
  return names;
}

struct BasisFlags {
  DomainFlags domain;
  std::string samples;
  bool samples_unchecked = false;
  std::string weights = "unit";
  std::string graph_method = "naive";
  std::string basis = "ggk";
  int kernels = 10;
  double sigma = 5.0;
  std::string center_strategy = "goals-uniform";
  std::vector<int> centers;
  std::uint64_t seed = 1;
  std::string engine = "auto";
  bool normalized = false;
  int levels = 10;
  double precision = 1e-10;
  std::string dw_order = "global-first";
  std::string dw_construction = "qr-tree";
  std::string out;
  bool json = false;
  bool quiet = false;
  double progress_after = 2.0;
};

void Run(const BasisFlags& flags) {
  const Stopwatch started;
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const SampleSet samples =
      SampleSet::ReadCsv(flags.samples, domain.get(), !flags.samples_unchecked);
  SampleGraphOptions graph_options;
  graph_options.weights = EdgeWeightsFromString(flags.weights);
  graph_options.method = GraphMethod::Parse(flags.graph_method);
  const Graph graph = BuildSampleGraph(samples, *domain, graph_options);

  BasisOptions options;
  if (PeerBasisSpec::IsPeerSpec(flags.basis)) {
    options.peer = PeerBasisSpec::Parse(flags.basis);
    options.type = options.peer.type;
  } else {
    options.type = BasisTypeFromString(flags.basis);
  }
  options.num_features = flags.kernels;
  options.sigma = flags.sigma;
  options.centers.strategy = CenterStrategyFromString(flags.center_strategy);
  options.centers.centers.assign(flags.centers.begin(), flags.centers.end());
  if (!flags.centers.empty() && options.centers.strategy != CenterStrategy::kExplicit) {
    throw InvalidArgument("--centers needs --center-strategy explicit");
  }
  if (flags.engine != "auto") {
    options.ggk.automatic_engine = false;
    options.ggk.engine = ShortestPathAlgorithmFromString(flags.engine);
  }
  options.ggk.num_threads = 0;  // one basis: use every core for the center queries
  options.gle.normalized = flags.normalized;
  options.dw.levels = flags.levels;
  options.dw.precision = flags.precision;
  options.dw.order = DiffusionWaveletOrderFromString(flags.dw_order);
  options.dw.construction = DiffusionWaveletConstructionFromString(flags.dw_construction);
  if (!flags.quiet) options.dw.progress = DiffusionWaveletProgress(1000.0 * flags.progress_after);
  options.Memory(domain->num_states(), domain->coordinate_dimension()).Check("ggk basis");
  Rng rng = Rng::ForStream(flags.seed, 0, StreamPurpose::kCenters);
  const std::unique_ptr<StateBasis> basis = CreateStateBasis(options, *domain, graph, rng);
  const double time_ms = started.ElapsedMs();

  const int n = basis->num_states();
  const int p = basis->num_features();
  if (!flags.out.empty()) {
    WriteFileAtomically(flags.out, [&](std::ostream& out) {
      out << "state," << domain->CoordinateHeader();
      for (int j = 0; j < p; ++j) out << ",f" << j;
      out << '\n';
      fmt::memory_buffer line;
      for (StateId s = 0; s < n; ++s) {
        line.clear();
        fmt::format_to(std::back_inserter(line), "{},{}", s, domain->CoordinateFields(s));
        for (int j = 0; j < p; ++j)
          fmt::format_to(std::back_inserter(line), ",{}", basis->Value(s, j));
        line.push_back('\n');
        out.write(line.data(), static_cast<std::streamsize>(line.size()));
      }
    });
  }
  nlohmann::json j = {{"basis", PeerBasisSpec::IsPeer(basis->type()) ? options.peer.ToString()
                                                                     : ToString(basis->type())},
                      {"states", n},
                      {"kernels", p},
                      {"domain", flags.domain.spec},
                      {"goal", flags.domain.goal},
                      {"samples_file", flags.samples},
                      {"seed", flags.seed},
                      {"graph_arcs", graph.num_arcs()},
                      {"graph_method", graph_options.method.ToString()},
                      {"time_ms", time_ms}};
  if (!basis->centers().empty()) {
    j["centers"] = basis->centers();
    j["sigma"] = flags.sigma;
    j["center_strategy"] = flags.center_strategy;
  }
  if (const auto* ggk = dynamic_cast<const GeodesicGaussianBasis*>(basis.get()))
    j["engine"] = ToString(ggk->engine());
  std::string detail;
  if (const auto* gle = dynamic_cast<const LaplacianEigenBasis*>(basis.get())) {
    j["eigenvalues"] = gle->eigenvalues();
    j["residuals"] = gle->residuals();
    j["solver"] = gle->solver();
    detail = fmt::format("eigenvalues {:.4g} .. {:.4g} ({} solver), largest residual {:.2g}",
                         gle->eigenvalues().front(), gle->eigenvalues().back(), gle->solver(),
                         *std::max_element(gle->residuals().begin(), gle->residuals().end()));
  }
  if (const auto* dw = dynamic_cast<const DiffusionWaveletBasis*>(basis.get())) {
    j["construction"] = flags.dw_construction;
    j["dw_solver"] = dw->solver();
    j["first_level"] = dw->first_level();
    j["level_sizes"] = dw->level_sizes();
    j["dictionary_size"] = dw->dictionary_size();
    detail = fmt::format(
        "{} construction ({}), level sizes {} from level {}, dictionary {} "
        "functions",
        flags.dw_construction, dw->solver(), fmt::join(dw->level_sizes(), " "), dw->first_level(),
        dw->dictionary_size());
  }
  if (!basis->centers().empty()) {
    detail = fmt::format("sigma {}, centers {} ({})", flags.sigma, fmt::join(basis->centers(), ","),
                         flags.center_strategy);
  }
  if (!flags.out.empty()) j["out"] = flags.out;
  if (flags.json) {
    std::cout << j.dump() << '\n';
  } else {
    std::cout << fmt::format(
        "{} basis: {} states, {} functions, sample graph {} arcs, {:.1f} ms\n{}\n",
        ToString(basis->type()), n, p, graph.num_arcs(), time_ms, detail);
    if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  }
}

}  // namespace

void AddBasisCommand(CLI::App& app) {
  auto flags = std::make_shared<BasisFlags>();
  CLI::App* command = app.add_subcommand(
      "basis", "Build a basis (OGK, GGK, GLE, DW) on a sample graph; CSV per state");
  flags->domain.Add(command);
  command->add_option("--samples", flags->samples, "Sample CSV (s,a,r,s_next,absorbing)")
      ->required();
  command->add_flag("--samples-unchecked", flags->samples_unchecked,
                    "Do not check that the domain can make each sampled transition");
  command->add_option("--weights", flags->weights, "Sample graph edge weights: unit or euclidean")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kEdgeWeightsNames)));
  command
      ->add_option("--graph-method", flags->graph_method,
                   "How the sample graph is built: naive, min-count:K, min-share:Q, neg-log-p or "
                   "prune:R[:K] (docs/robust-graphs.md)")
      ->capture_default_str();
  command
      ->add_option("--basis", flags->basis,
                   "Family: ogk, ggk, gle, dw, or a peer basis on the domain's coordinates "
                   "(fourier[:order=3,...], poly[:degree=2], tiles[:tilings=8,tiles=8], "
                   "rbf-grid[:grid=5,sigma=0.2]; docs/bases-comparison.md)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            if (text == "ogk" || text == "ggk" || text == "gle" || text == "dw") return "";
            if (!PeerBasisSpec::IsPeerSpec(text)) {
              return fmt::format(
                  "'{}' must be ogk, ggk, gle, dw, fourier, poly, tiles or rbf-grid (the last "
                  "four with :KEY=VALUE,... parameters)",
                  Printable(text, 40));
            }
            std::string checked = text;
            return BasisChoice()(checked);
          },
          "BASIS"));
  command
      ->add_option("--kernels", flags->kernels,
                   "Number of functions p (kernels, eigenvectors or wavelets)")
      ->capture_default_str()
      ->check(Rule(BasisOptions::kKernelsRule));
  command->add_option("--sigma", flags->sigma, "Gaussian width (ogk, ggk)")
      ->capture_default_str()
      ->check(Rule(kKernelWidthRule));
  command
      ->add_option("--center-strategy", flags->center_strategy,
                   "goals-uniform, uniform, evenly-spaced, goals-farthest or explicit")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kCenterStrategyNames)));
  command
      ->add_option("--centers", flags->centers,
                   "Explicit centers, 0-based state ids, comma separated")
      ->delimiter(',');
  AddSeedOption(command, flags->seed, "Seed of the center choice");
  command
      ->add_option(
          "--engine", flags->engine,
          "GGK shortest paths: auto, naive, binary, binary-lazy, fibonacci, alt, bfs, radix, "
          "bidirectional, bidirectional-alt")
      ->capture_default_str()
      ->check(CLI::IsMember(WithAuto(EnumNames(kShortestPathAlgorithmNames))));
  command->add_flag("--normalized", flags->normalized,
                    "GLE: normalized Laplacian I - D^-1/2 W D^-1/2");
  command->add_option("--levels", flags->levels, "DW: levels")
      ->capture_default_str()
      ->check(Rule(DiffusionWaveletBasis::kLevelsRule));
  command->add_option("--precision", flags->precision, "DW: Gram-Schmidt precision")
      ->capture_default_str()
      ->check(Rule(DiffusionWaveletBasis::kPrecisionRule));
  command->add_option("--dw-order", flags->dw_order, "DW: global-first or local-first")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kDiffusionWaveletOrderNames)));
  AddDwConstructionOption(command, flags->dw_construction);
  command->add_option("--out", flags->out, "CSV: state,x,y (theta1,theta2 for the arm),f0..f{P-1}");
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->add_flag("--quiet", flags->quiet, "No progress lines on stderr");
  command
      ->add_option("--progress-after", flags->progress_after,
                   "Seconds after which DW prints one progress line per level on stderr")
      ->capture_default_str()
      ->check(Between(0.0, 1e6));
  command->callback([flags, command] {
    RefuseOptionsNotFor(flags->basis, GivenOptions(*command));
    Run(*flags);
  });
}

}  // namespace ggk::cli
