// ggk reference: a near-exact V* and policy of a continuous testbed (mountain-car, puddle-world,
// inverted-pendulum, acrobot, pinball) by value iteration on a grid (GridReference), with its
// grid-refinement error and how its greedy policy does in the domain's test.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/state_space_domain.h"
#include "ggk/validation/continuous_rollout.h"
#include "ggk/validation/grid_reference.h"

namespace ggk::cli {
namespace {

struct ReferenceFlags {
  std::string domain;
  std::string resolution;
  std::string compare;
  double gamma = 0.99;
  double tolerance = 1e-9;
  int max_sweeps = 100000;
  int eval_states = 1000;
  int threads = 1;
  std::uint64_t seed = 1;
  std::string out;
  std::string values_out;
  bool json = false;
};

std::unique_ptr<StateSpaceDomain> LoadStateSpaceDomain(const std::string& spec) {
  std::unique_ptr<ContinuousDomain> domain = LoadContinuousDomain(spec);
  auto* state_space = dynamic_cast<StateSpaceDomain*>(domain.get());
  if (state_space == nullptr) {
    throw InvalidArgument(fmt::format(
        "--domain {}: a grid reference needs a domain that can be stepped from any state "
        "(mountain-car, puddle-world, inverted-pendulum, acrobot, pinball:PATH)",
        spec));
  }
  domain.release();
  return std::unique_ptr<StateSpaceDomain>(state_space);
}

void WriteValues(const std::string& path, const StateSpaceDomain& domain,
                 const GridReference& ref) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    for (const std::string& name : domain.StateNames()) out << name << ',';
    out << "value,action\n";
    for (Eigen::Index node = 0; node < ref.values().size(); ++node) {
      const Eigen::VectorXd s = ref.NodeState(node);
      for (Eigen::Index k = 0; k < s.size(); ++k) out << fmt::format("{},", s[k]);
      out << fmt::format(
          "{},{}\n", ref.values()[node],
          domain.IsTerminal(s) ? "" : domain.ActionName(ref.GreedyAction(domain, s)));
    }
  });
}

void Run(const ReferenceFlags& flags) {
  const std::unique_ptr<StateSpaceDomain> domain = LoadStateSpaceDomain(flags.domain);
  GridReference::Options options;
  options.resolution =
      ParseDimensions("--resolution", flags.resolution, domain->dimension(), 2, 65535);
  options.gamma = flags.gamma;
  options.tolerance = flags.tolerance;
  options.max_sweeps = flags.max_sweeps;
  options.num_threads = flags.threads;
  GridReference::Options coarse = options;
  if (!flags.compare.empty())
    coarse.resolution = ParseDimensions("--compare", flags.compare, domain->dimension(), 2, 65535);
  GridReference::Memory(*domain, options.resolution)
      .Add(flags.compare.empty() ? MemoryEstimate()
                                 : GridReference::Memory(*domain, coarse.resolution))
      .Check("ggk reference");
  const GridReference ref = GridReference::Compute(*domain, options);
  if (!flags.out.empty()) ref.WriteFile(flags.out);
  if (!flags.values_out.empty()) WriteValues(flags.values_out, *domain, ref);

  const std::vector<Eigen::VectorXd> states = domain->EvaluationStates(flags.eval_states);
  std::optional<GridReference> other;
  RefinementError refinement;
  if (!flags.compare.empty()) {
    other = GridReference::Compute(*domain, coarse);
    refinement = CompareReferences(ref, *other, states);
  }
  // The reference's own greedy policy in the domain's test.
  Rng rng = Rng::ForStream(flags.seed, 0, StreamPurpose::kTest);
  const ContinuousTestResult test = TestContinuousPolicy(
      [&](const Eigen::VectorXd& s) { return ref.GreedyAction(*domain, s); }, *domain, rng);

  std::vector<std::string> warnings;
  if (!ref.converged()) {
    warnings.push_back(fmt::format(
        "value iteration stopped at --max-sweeps {} with a last change of {:.3g} above the "
        "tolerance {:.3g}: the reference is not converged",
        flags.max_sweeps, ref.residual(), flags.tolerance));
  }
  if (other && !other->converged()) {
    warnings.push_back(
        "the --compare reference did not converge: the refinement error is not "
        "that of two converged grids");
  }
  if (flags.json) {
    nlohmann::json j{{"domain", domain->name()},
                     {"settings", domain->settings()},
                     {"resolution", ref.resolution()},
                     {"nodes", ref.values().size()},
                     {"gamma", ref.gamma()},
                     {"sweeps", ref.sweeps()},
                     {"residual", ref.residual()},
                     {"converged", ref.converged()},
                     {"compute_ms", ref.compute_ms()},
                     {"evaluation_states", states.size()},
                     {"test_score", test.score},
                     {"test_scores", test.scores},
                     {"test_successes", test.successes},
                     {"test_failures", test.failures},
                     {"test_mean_steps", test.mean_steps},
                     {"test_steps", domain->test_protocol()->steps},
                     {"warnings", warnings},
                     {"out", flags.out.empty() ? nlohmann::json() : nlohmann::json(flags.out)}};
    if (other) {
      j["refinement"] = {{"resolution", other->resolution()},
                         {"max_abs", refinement.max_abs},
                         {"rms", refinement.rms},
                         {"compute_ms", other->compute_ms()},
                         {"converged", other->converged()}};
    }
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format(
      "{} reference on a {} grid ({} nodes), gamma {}: {} sweeps, last change {:.3g} ({}), "
      "{:.0f} ms\n",
      domain->name(), fmt::join(ref.resolution(), "x"), ref.values().size(), ref.gamma(),
      ref.sweeps(), ref.residual(), ref.converged() ? "converged" : "not converged",
      ref.compute_ms());
  if (other) {
    std::cout << fmt::format(
        "refinement: against {} on {} evaluation states, max |difference| {:.4g}, rms {:.4g}\n",
        fmt::join(other->resolution(), "x"), states.size(), refinement.max_abs, refinement.rms);
  }
  std::cout << fmt::format(
      "its greedy policy in the test: mean score {:.2f} over {} runs of at most {} steps ({} "
      "reached the goal, {} failed, {:.1f} steps on average)\n",
      test.score, test.scores.size(), domain->test_protocol()->steps, test.successes, test.failures,
      test.mean_steps);
  for (const std::string& w : warnings) std::cout << "warning: " << w << '\n';
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  if (!flags.values_out.empty()) std::cout << "wrote " << flags.values_out << '\n';
}

}  // namespace

void AddReferenceCommand(CLI::App& app) {
  auto flags = std::make_shared<ReferenceFlags>();
  CLI::App* command = app.add_subcommand(
      "reference",
      "Near-exact V* of a continuous testbed by value iteration on a grid (docs/classic.md)");
  command
      ->add_option(
          "--domain", flags->domain,
          "mountain-car, puddle-world, inverted-pendulum or acrobot, each [:PARAMETER_FILE], or "
          "pinball:CONFIG")
      ->required();
  command
      ->add_option("--resolution", flags->resolution,
                   "Grid nodes per state component, e.g. 500x500 (acrobot: 4 numbers)")
      ->required();
  command->add_option("--compare", flags->compare,
                      "A second resolution; reports the difference of the two references on the "
                      "evaluation states (the grid-refinement error)");
  command->add_option("--gamma", flags->gamma, "Discount factor, 0 <= gamma < 1")
      ->capture_default_str()
      ->check(Rule(kDiscountRule));
  command->add_option("--tolerance", flags->tolerance, "Stop when a sweep changes no value more")
      ->capture_default_str()
      ->check(Positive());
  command->add_option("--max-sweeps", flags->max_sweeps, "Value-iteration sweeps at most")
      ->capture_default_str()
      ->check(IntegerIn(1, 100'000'000));
  command
      ->add_option("--eval-states", flags->eval_states,
                   "Evaluation states (the domain's fixed Halton set) for --compare")
      ->capture_default_str()
      ->check(IntegerIn(1, 10'000'000));
  command->add_option("--threads", flags->threads, "Threads (results do not depend on them)")
      ->capture_default_str()
      ->check(IntegerIn(0, 1024));
  AddSeedOption(command, flags->seed, "Seed of the test's noise");
  command->add_option("--out", flags->out, "Write the reference (ggk lspi --reference reads it)");
  command->add_option("--values-out", flags->values_out,
                      "Write every grid node: its state, V* and greedy action (CSV)");
  command->add_flag("--json", flags->json, "Print one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
