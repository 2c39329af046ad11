// ggk tune: tune the Gaussian width(s) of GGK or OGK from samples (Ceres), then run LSPI with them.

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.h"
#include "domain_flags.h"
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
  bool per_kernel = false;
  std::string objective = "cv-td";
  int folds = 5;
  std::vector<double> starts = WidthTuner::Options().starts;
  bool all_starts = false;
  int rounds = 3;
  bool json = false;
};

void Run(const TuneFlags& flags) {
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const SampleSet samples = flags.sampling.Load(*domain);
  MethodSpec method;
  method.basis.type = BasisTypeFromString(flags.basis);
  method.basis.num_features = flags.kernels;
  method.basis.sigma = flags.sigma;
  method.extension = method.basis.type == BasisType::kGeodesicGaussian ? ActionExtension::kShift
                                                                       : ActionExtension::kCopy;
  WidthTuner::Options tuning;
  tuning.objective = WidthObjectiveFromString(flags.objective);
  tuning.per_kernel = flags.per_kernel;
  tuning.folds = flags.folds;
  tuning.starts = flags.starts;
  tuning.screen_starts = !flags.all_starts;
  tuning.seed = flags.sampling.seed;
  const double gamma = 0.9;
  const ExactSolution exact = SolveExactly(domain->TrueMdp(gamma), ExactSolverOptions());
  const TunedTrialResult r = RunTunedTrial(method, tuning, *domain, samples, exact, gamma,
                                           flags.sampling.seed, 0, flags.rounds);
  std::vector<double> sorted = r.sigmas;
  std::sort(sorted.begin(), sorted.end());
  const double sigma =
      sorted[sorted.size() / 2];  // the global width, or the median per-kernel width
  if (flags.json) {
    nlohmann::json j = {{"sigma", sigma},
                        {"objective", flags.objective},
                        {"objective_before", r.objective_before},
                        {"objective_after", r.objective_after},
                        {"fraction_optimal", r.trial.metrics.fraction_optimal},
                        {"mse", r.trial.metrics.mse},
                        {"rounds", r.rounds},
                        {"evaluations", r.evaluations},
                        {"tune_ms", r.tune_ms},
                        {"lspi_ms", r.trial.lspi_ms}};
    if (flags.per_kernel) j["sigmas"] = r.sigmas;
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
      ->check(CLI::PositiveNumber);
  command->add_option("--sigma", flags->sigma, "Starting width of the first LSPI run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_flag("--per-kernel", flags->per_kernel,
                    "Tune one width per kernel instead of one global width");
  command
      ->add_option(
          "--objective", flags->objective,
          "cv-td or mspbe (from samples, cross-validated) or oracle-mse (studies only: uses V*)")
      ->capture_default_str()
      ->check(CLI::IsMember({"cv-td", "mspbe", "oracle-mse"}));
  command->add_option("--folds", flags->folds, "Folds of cv-td and mspbe")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  command
      ->add_option("--starts", flags->starts,
                   "Starting widths, comma-separated; the one of smallest objective is run")
      ->delimiter(',')
      ->capture_default_str();
  command->add_flag("--all-starts", flags->all_starts,
                    "Run Levenberg-Marquardt from every start and keep the best end");
  command->add_option("--rounds", flags->rounds, "Rounds of tune-then-LSPI")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
