// ggk lspi: learn a policy from samples with one basis and score it against the exact solution.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/state_table.h"
#include "ggk/validation/trial.h"

namespace ggk::cli {
namespace {

struct LspiFlags {
  DomainFlags domain;
  SampleSourceFlags sampling;
  double gamma = 0.9;
  std::string basis = "ggk";
  int kernels = 10;
  double sigma = 5.0;
  std::string center_strategy;
  std::string extension;
  std::string solver = "dense-qr";
  double ridge = 0.0;
  std::string form = "fixed-point";
  int max_iterations = 20;
  std::string out;
  bool json = false;
  bool history = false;
};

void Run(const LspiFlags& flags) {
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const SampleSet samples = flags.sampling.Load(*domain);
  MethodSpec method;
  // "ggk-copy" is the paper's GGK': uniform centers, copy scheme.
  const bool ggk_prime = flags.basis == "ggk-copy";
  method.name = ggk_prime ? "GGK'" : flags.basis;
  method.basis.type = BasisTypeFromString(ggk_prime ? "ggk" : flags.basis);
  method.basis.num_features =
      method.basis.type == BasisType::kTabular ? domain->num_states() : flags.kernels;
  method.basis.sigma = flags.sigma;
  method.basis.centers.strategy =
      CenterStrategyFromString(!flags.center_strategy.empty() ? flags.center_strategy
                               : ggk_prime                    ? "uniform"
                                                              : "goals-uniform");
  // GGK' is the paper's uniform-centers, copy-extension variant.
  method.extension = !flags.extension.empty() ? ActionExtensionFromString(flags.extension)
                     : ggk_prime              ? ActionExtension::kCopy
                                              : DefaultExtension(method.basis.type);
  method.lspi.max_iterations = flags.max_iterations;
  method.lspi.lstd.solver = LinearSolverTypeFromString(flags.solver);
  method.lspi.lstd.ridge = flags.ridge;
  method.lspi.lstd.form = LstdFormFromString(flags.form);

  const Mdp mdp = domain->TrueMdp(flags.gamma);
  const ExactSolution exact = SolveExactly(mdp, ExactSolverOptions());
  const TrialResult r =
      RunTrial(method, *domain, samples, exact, flags.gamma, flags.sampling.seed, 0);

  if (!flags.out.empty()) WriteStateTable(flags.out, *domain, exact, r.lspi.q, r.lspi.policy);
  if (flags.json) {
    nlohmann::json j{{"method", method.name},
                     {"basis", ToString(method.basis.type)},
                     {"extension", ToString(method.extension)},
                     {"kernels", method.basis.num_features},
                     {"features", r.num_features},
                     {"sigma", flags.sigma},
                     {"samples", samples.size()},
                     {"mse", r.metrics.mse},
                     {"fraction_optimal", r.metrics.fraction_optimal},
                     {"fraction_locally_optimal", r.metrics.fraction_locally_optimal},
                     {"iterations", r.lspi_iterations},
                     {"termination", ToString(r.termination)},
                     {"rank", r.rank},
                     {"fallback_used", r.fallback_used},
                     {"graph_ms", r.graph_ms},
                     {"basis_ms", r.basis_ms},
                     {"lspi_ms", r.lspi_ms},
                     {"total_ms", r.total_ms}};
    flags.domain.Record(j);
    flags.sampling.Record(j);
    j["gamma"] = flags.gamma;
    j["solver"] = ToString(method.lspi.lstd.solver);
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format(
      "{} on {}: {} kernels ({} features, {}), sigma {}, {} samples\n"
      "LSPI {} after {} iterations (rank {}{})\n"
      "MSE {:.4g}, fraction of optimal states {:.4f}, locally optimal {:.4f}\n"
      "time: graph {:.2f} ms, basis {:.2f} ms, LSPI {:.2f} ms, total {:.2f} ms\n",
      method.name, domain->name(), method.basis.num_features,
      method.basis.num_features * domain->num_actions(), ToString(method.extension), flags.sigma,
      samples.size(), ToString(r.termination), r.lspi_iterations, r.rank,
      r.fallback_used ? ", minimum-norm fallback used" : "", r.metrics.mse,
      r.metrics.fraction_optimal, r.metrics.fraction_locally_optimal, r.graph_ms, r.basis_ms,
      r.lspi_ms, r.total_ms);
  if (flags.history) {
    std::cout << "iteration  weight_change  policy_changes  rank  condition  fallback\n";
    for (std::size_t i = 0; i < r.history.size(); ++i) {
      const auto& h = r.history[i];
      std::cout << fmt::format("{:9}  {:13.4g}  {:14}  {:4}  {:9.3g}  {}\n", i + 1, h.weight_change,
                               h.policy_changes, h.lstd.rank, h.lstd.condition_estimate,
                               h.lstd.fallback_used ? h.lstd.fallback_reason : "-");
    }
  }
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
}

}  // namespace

void AddLspiCommand(CLI::App& app) {
  auto flags = std::make_shared<LspiFlags>();
  CLI::App* command = app.add_subcommand(
      "lspi", "Learn a policy by LSPI with one basis; score it against the exact solution");
  flags->domain.Add(command);
  flags->sampling.Add(command);
  AddGammaOption(command, flags->gamma);
  command
      ->add_option("--basis", flags->basis,
                   "ggk, ggk-copy (GGK': uniform centers, copy), ogk, gle, dw or tabular")
      ->capture_default_str()
      ->check(CLI::IsMember({"ggk", "ggk-copy", "ogk", "gle", "dw", "tabular"}));
  command->add_option("--kernels", flags->kernels, "Number of state functions p (k = 4 p features)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--sigma", flags->sigma, "Gaussian width")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--center-strategy", flags->center_strategy,
                   "goals-uniform (default; uniform for ggk-copy), uniform, evenly-spaced")
      ->check(CLI::IsMember({"goals-uniform", "uniform", "evenly-spaced"}));
  command
      ->add_option("--extension", flags->extension,
                   "copy or shift (default: shift for ggk, copy otherwise)")
      ->check(CLI::IsMember(EnumNames(kActionExtensionNames)));
  command
      ->add_option("--solver", flags->solver,
                   "LSTD-Q solver: dense-qr, dense-lu, sparse-lu, sparse-qr")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kLinearSolverTypeNames)));
  command->add_option("--ridge", flags->ridge, "Ridge lambda >= 0")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--form", flags->form, "fixed-point or bellman-residual")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kLstdFormNames)));
  command->add_option("--max-iterations", flags->max_iterations, "LSPI iteration cap")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option(
      "--out", flags->out,
      "CSV per state: state,x,y,is_goal,v_star,v_hat,policy,optimal_policy,action_optimal");
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->add_flag("--history", flags->history, "Print LSPI's per-iteration history");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
