// ggk tune: tune the Gaussian width(s) of GGK or OGK from samples (Ceres), then run LSPI with them.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/domains/true_model_memory.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/tuned_trial.h"

namespace ggk::cli {
namespace {

struct TuneFlags {
  DomainFlags domain;
  SampleSourceFlags sampling;
  std::string basis = "ggk";
  int kernels = 10;
  double sigma = 5.0;
  double support = 0.0;  // 0: full kernels
  bool per_kernel = false;
  double shrinkage = 0.0;
  std::string objective = "policy-value";
  std::string refine_objective = "cv-td";
  int folds = 5;
  std::vector<double> starts = WidthTuner::Options().starts;
  const CLI::Option* starts_option = nullptr;
  bool all_starts = false;
  double min_sigma = WidthTuner::Options().min_sigma;
  double max_sigma = WidthTuner::Options().max_sigma;
  int rounds = 3;
  int scan = 0;
  double gamma = 0.9;
  bool json = false;
};

void Run(const TuneFlags& flags) {
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  MethodSpec method;
  method.basis.type = BasisTypeFromString(flags.basis);
  method.basis.num_features = flags.kernels;
  method.basis.sigma = flags.sigma;
  if (flags.support > 0.0) method.basis.support = flags.support;
  method.extension = DefaultExtension(method.basis.type);
  TrialMemory(method, domain->num_states(), domain->num_actions(), flags.sampling.MaxCount(),
              domain->coordinate_dimension())
      .Add(TrueModelMemory(*domain))
      .Check("ggk tune");
  const SampleSet samples = flags.sampling.Load(*domain);
  WidthTuner::Options tuning;
  tuning.objective = WidthObjectiveFromString(flags.objective);
  if (tuning.objective == WidthObjective::kPolicyValue && flags.starts_option != nullptr &&
      flags.starts_option->count() > 0) {
    throw InvalidArgument(
        "--starts: policy-value has no starts (it searches [--min-sigma, --max-sigma]); starts "
        "belong to cv-td, mspbe and oracle-mse");
  }
  tuning.per_kernel = flags.per_kernel;
  tuning.refine_objective = WidthObjectiveFromString(flags.refine_objective);
  tuning.shrinkage = flags.shrinkage;
  tuning.folds = flags.folds;
  tuning.starts = flags.starts;
  tuning.screen_starts = !flags.all_starts;
  tuning.min_sigma = flags.min_sigma;
  tuning.max_sigma = flags.max_sigma;
  tuning.seed = flags.sampling.seed;
  const double gamma = flags.gamma;
  const ExactSolution exact = SolveExactly(domain->TrueMdp(gamma), ExactSolverOptions());
  std::vector<double> scan;
  for (int i = 0; i < flags.scan; ++i) {  // log-spaced over the bounds
    const double u = flags.scan == 1 ? 0.5 : static_cast<double>(i) / (flags.scan - 1);
    scan.push_back(tuning.min_sigma * std::pow(tuning.max_sigma / tuning.min_sigma, u));
  }
  const TunedTrialResult r = RunTunedTrial(method, tuning, *domain, samples, exact, gamma,
                                           flags.sampling.seed, 0, flags.rounds, scan);
  const double sigma = r.median_sigma();
  if (flags.json) {
    nlohmann::json j = {
        {"sigma", sigma},
        {"objective", flags.objective},
        {"objective_before", r.objective_before},
        {"objective_after", r.objective_after},
        {"fraction_optimal", r.trial.metrics.fraction_optimal},
        {"mse", r.trial.metrics.mse},
        {"rounds", r.rounds},
        {"evaluations", r.evaluations},
        {"tune_ms", r.tune_ms},
        {"lspi_ms", r.trial.lspi_ms},
        {"basis", flags.basis},
        {"kernels", flags.kernels},
        {"start_sigma", flags.sigma},
        {"support", flags.support > 0.0 ? nlohmann::json(flags.support) : nlohmann::json("full")},
        {"gamma", gamma}};
    flags.domain.Record(*domain, j);
    flags.sampling.Record(j);
    if (flags.per_kernel) {  // one width per kernel, also when the refinement was not kept
      j["sigmas"] = r.sigmas.size() == 1
                        ? std::vector<double>(static_cast<std::size_t>(flags.kernels), r.sigmas[0])
                        : r.sigmas;
    }
    if (flags.per_kernel && tuning.objective == WidthObjective::kPolicyValue) {
      j["refine_objective"] = flags.refine_objective;
      j["refined"] = r.refined;
      j["refined_score"] = r.refined_score;
    }
    if (!r.scan.empty()) j["scan"] = r.scan;
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format(
      "{} with {} kernels on {}: tuned {} by {} ({} round(s))\n"
      "sigma {}\n"
      "objective {:.6g} -> {:.6g}; {}\n"
      "LSPI with the tuned width: fraction of optimal states {:.4f}, MSE {:.4g}\n"
      "tuning {:.1f} ms, {} objective evaluations: {:.1f} times the final LSPI run ({:.2f} ms)\n",
      flags.basis, flags.kernels, domain->name(),
      flags.per_kernel ? "per-kernel widths" : "one width", flags.objective, r.rounds,
      flags.per_kernel
          ? fmt::format("{:.3g} (median; all: {:.3g})", sigma, fmt::join(r.sigmas, " "))
          : fmt::format("{:.4g}", sigma),
      r.objective_before, r.objective_after, r.ceres_report, r.trial.metrics.fraction_optimal,
      r.trial.metrics.mse, r.tune_ms, r.evaluations, r.tune_ms / std::max(r.trial.lspi_ms, 1e-9),
      r.trial.lspi_ms);
  if (!r.scan.empty()) {
    std::cout << (tuning.objective == WidthObjective::kPolicyValue
                      ? "score of every width tried (policy-value):\n"
                      : "objective of the last round's policy (one global "
                        "width):\n");
    for (const auto& [width, value] : r.scan)
      std::cout << fmt::format("  {:8.4g}  {:.6g}\n", width, value);
  }
}

}  // namespace

void AddTuneCommand(CLI::App& app) {
  auto flags = std::make_shared<TuneFlags>();
  CLI::App* command = app.add_subcommand(
      "tune", "Tune Gaussian kernel widths from samples (Ceres) and run LSPI with them");
  flags->domain.Add(command);
  flags->sampling.Add(command);
  command->add_option("--basis", flags->basis, "ggk (shift) or ogk (copy)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ggk", "ogk"}));
  command->add_option("--kernels", flags->kernels, "Number of kernels p")
      ->capture_default_str()
      ->check(Rule(BasisOptions::kKernelsRule));
  command->add_option("--sigma", flags->sigma, "Starting width of the first LSPI run")
      ->capture_default_str()
      ->check(Rule(kKernelWidthRule));
  command
      ->add_option("--support", flags->support,
                   "Compact support C: kernels are 0 beyond C sigma and features are sparse "
                   "(policy-value with one width only); default: full support")
      ->check(Rule(kKernelSupportRule));
  command->add_flag("--per-kernel", flags->per_kernel,
                    "Tune one width per kernel instead of one global width (with policy-value: a "
                    "Ceres refinement of the searched width, kept when its policy scores at least "
                    "as well)");
  command
      ->add_option("--refine-objective", flags->refine_objective,
                   "With policy-value and --per-kernel: the Ceres objective of the refinement")
      ->capture_default_str()
      ->check(CLI::IsMember({"cv-td", "mspbe", "oracle-mse"}));
  command
      ->add_option("--shrinkage", flags->shrinkage,
                   "With --per-kernel: penalty pulling the log-widths toward their mean")
      ->capture_default_str()
      ->check(Rule(WidthTuner::kShrinkageRule));
  command
      ->add_option(
          "--objective", flags->objective,
          "policy-value (each width's greedy policy valued on the samples' model; a search over "
          "LSPI runs), cv-td or mspbe (Ceres, cross-validated), or oracle-mse (studies only: uses "
          "V*)")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kWidthObjectiveNames)));
  command->add_option("--folds", flags->folds, "Folds of cv-td and mspbe")
      ->capture_default_str()
      ->check(Rule(WidthTuner::kFoldsRule));
  flags->starts_option =
      command
          ->add_option("--starts", flags->starts,
                       "Starting widths, comma-separated; the one of smallest objective is run")
          ->delimiter(',')
          ->capture_default_str();
  command->add_option("--min-sigma", flags->min_sigma, "Lower bound on the widths")
      ->capture_default_str()
      ->check(Rule(kKernelWidthRule));
  command->add_option("--max-sigma", flags->max_sigma, "Upper bound on the widths")
      ->capture_default_str()
      ->check(Rule(kKernelWidthRule));
  command->add_flag("--all-starts", flags->all_starts,
                    "Run Levenberg-Marquardt from every start and keep the best end");
  command->add_option("--rounds", flags->rounds, "Rounds of tune-then-LSPI")
      ->capture_default_str()
      ->check(Rule(kTuneRoundsRule));
  command
      ->add_option("--scan", flags->scan,
                   "Also print the objective at this many log-spaced widths over the bounds, for "
                   "the policy of the last round")
      ->check(IntegerIn(0, 10000));
  AddGammaOption(command, flags->gamma);
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
