// ggk lspi: learn a policy from samples with one basis and score it against the exact solution.

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/domains/true_model_memory.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/policy_metrics.h"
#include "ggk/validation/state_table.h"
#include "ggk/validation/trial.h"
#include "lspi_flags.h"
#include "progress_lines.h"

namespace ggk::cli {
namespace {

// The start of --trajectory-from: a state id, or the name of one of the domain's path examples
// (the arm's A and B).
StateId TrajectoryStart(const Domain& domain, const std::string& from) {
  for (const auto& [name, state] : domain.path_examples()) {
    if (name == from) return state;
  }
  StateId s = -1;
  const auto [end, ec] = std::from_chars(from.data(), from.data() + from.size(), s);
  if (from.empty() || ec != std::errc() || end != from.data() + from.size() || s < 0 ||
      s >= domain.num_states()) {
    throw InvalidArgument(fmt::format(
        "--trajectory-from '{}' is neither a state id in [0, {}) nor a path example of the "
        "domain",
        Printable(from), domain.num_states()));
  }
  return s;
}

void Run(const LspiFlags& flags) {
  if (!flags.continuous_samples.empty() || flags.domain.continuous()) {
    RunContinuousLspi(flags);
    return;
  }
  if (flags.domain.spec.empty()) {
    throw InvalidArgument(
        "ggk lspi needs --domain (a maze, an arm or a Khepera arena) or --continuous-samples");
  }
  for (const auto& [set, name] : {std::pair{!flags.model_out.empty(), "--model-out"},
                                  std::pair{!flags.q_out.empty(), "--q-out"},
                                  std::pair{!flags.test_domain.empty(), "--test-domain"},
                                  std::pair{!flags.reference.empty(), "--reference"},
                                  std::pair{flags.given.contains("--eval-states"), "--eval-states"},
                                  std::pair{flags.actions != 0, "--actions"},
                                  std::pair{flags.trajectory_steps != 0, "--trajectory-steps"}}) {
    if (set) {
      throw InvalidArgument(
          fmt::format("{} is for continuous states (--continuous-samples or a continuous --domain: "
                      "khepera:PATH, mountain-car, ...)",
                      name));
    }
  }
  // Flags that do not apply to the chosen method are refused by name, not ignored.
  if (flags.given.contains("--threads")) {
    throw InvalidArgument(
        "--threads is for continuous states (--continuous-samples or a continuous --domain); "
        "finite domains run on one thread");
  }
  RefuseOptionsNotFor(flags.basis, flags.given);
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  MethodSpec method = MethodForBasis(flags.basis, flags.kernels, flags.sigma, flags.center_strategy,
                                     flags.extension, domain->num_states());
  method.lspi.max_iterations = flags.max_iterations;
  method.graph.method = GraphMethod::Parse(flags.graph_method);
  if (flags.support > 0.0) method.basis.support = flags.support;
  TrialMemory(method, domain->num_states(), domain->num_actions(), flags.sampling.MaxCount(),
              domain->coordinate_dimension())
      .Add(TrueModelMemory(*domain))
      .Check("ggk lspi");
  const SampleSet samples = flags.sampling.Load(*domain);
  method.basis.dw.construction = DiffusionWaveletConstructionFromString(flags.dw_construction);
  if (!flags.quiet) {
    method.lspi.progress = [after_ms = 1000.0 * flags.progress_after](
                               const Lspi::Iteration& iteration, int number, double elapsed_ms) {
      PrintLspiProgress(iteration, number, elapsed_ms, after_ms);
    };
    method.basis.dw.progress = DiffusionWaveletProgress(1000.0 * flags.progress_after);
  }
  method.lspi.lstd.solver = LinearSolverTypeFromString(flags.solver);
  method.lspi.lstd.ridge = flags.ridge;
  method.lspi.lstd.form = LstdFormFromString(flags.form);
  method.lspi.lstd.rank_tolerance = flags.rank_tolerance;
  method.score_iterations = flags.history && flags.json;

  const Mdp mdp = domain->TrueMdp(flags.gamma);
  const ExactSolution exact = SolveExactly(mdp, ExactSolverOptions());
  const TrialResult r =
      RunTrial(method, *domain, samples, exact, flags.gamma, flags.sampling.seed, 0);

  if (!flags.out.empty()) WriteStateTable(flags.out, *domain, exact, r.lspi.q, r.lspi.policy);
  if (!flags.weights_out.empty()) {
    // One row per feature, in the paper's layout (index a + j m).
    WriteFileAtomically(flags.weights_out, [&](std::ostream& out) {
      out << "feature,action,kernel,weight\n";
      const int m = domain->num_actions();
      for (Eigen::Index i = 0; i < r.lspi.weights.size(); ++i) {
        out << fmt::format("{},{},{},{}\n", i, domain->ActionName(static_cast<ActionId>(i % m)),
                           i / m, r.lspi.weights[i]);
      }
    });
  }
  const TestProtocol* test = domain->test_protocol();
  std::vector<StateId> trajectory;
  if (!flags.trajectory_out.empty()) {
    const StateId start = TrajectoryStart(*domain, flags.trajectory_from);
    const int cap = test != nullptr ? test->step_cap : 2 * domain->num_states();
    trajectory = FollowPolicy(*domain, r.lspi.policy, start, cap);
    WriteTrajectory(flags.trajectory_out, *domain, trajectory);
  }
  if (flags.json) {
    nlohmann::json j{{"method", method.name},
                     {"basis", ToString(method.basis.type)},
                     {"extension", ToString(method.extension)},
                     {"graph_method", method.graph.method.ToString()},
                     {"kernels", method.basis.num_features},
                     {"features", r.num_features},
                     {"sigma", flags.sigma},
                     {"samples", samples.size()},
                     {"mse", r.metrics.mse},
                     {"fraction_optimal", r.metrics.fraction_optimal},
                     {"fraction_locally_optimal", r.metrics.fraction_locally_optimal},
                     {"fraction_optimal_ceiling", r.metrics.fraction_optimal_ceiling},
                     {"iterations", r.lspi_iterations},
                     {"termination", ToString(r.termination)},
                     {"rank", r.rank},
                     {"fallback_used", r.fallback_used},
                     {"condition_estimate",
                      std::isnan(r.condition) ? nlohmann::json() : nlohmann::json(r.condition)},
                     {"rank_tolerance", flags.rank_tolerance},
                     {"max_abs_weight", r.max_abs_weight},
                     {"flags", r.flags},
                     {"warnings", r.warnings},
                     {"graph_ms", r.graph_ms},
                     {"basis_ms", r.basis_ms},
                     {"lspi_ms", r.lspi_ms},
                     {"total_ms", r.total_ms}};
    flags.domain.Record(*domain, j);
    flags.sampling.Record(j);
    j["gamma"] = flags.gamma;
    // The back-end asked for and the one that ran (auto resolved), with A's size.
    j["solver_requested"] = ToString(method.lspi.lstd.solver);
    if (!r.history.empty()) {
      const LstdQ::Summary& last = r.history.back().lstd;
      j["solver"] = ToString(last.solver);
      j["nnz"] = last.nnz;
      j["unsampled_features"] = last.unsampled_features;
      j["fallback_reason"] = last.fallback_reason;
      if (last.solver == LinearSolverType::kIterative) {
        j["solver_iterations"] = last.solver_iterations;
        j["solver_residual"] = last.solver_residual;
      }
    }
    j["support"] = method.basis.support == kFullSupport ? nlohmann::json("full")
                                                        : nlohmann::json(method.basis.support);
    j["basis_nonzeros"] = r.basis_nonzeros;
    if (method.basis.type == BasisType::kDiffusionWavelet)
      j["dw_construction"] = ToString(method.basis.dw.construction);
    // Domains with a policy test (the arm): the share of its starts that reach a goal.
    j["success_rate"] = test != nullptr ? nlohmann::json(r.metrics.success_rate) : nlohmann::json();
    j["test_starts"] = r.metrics.test_starts;
    j["step_cap"] = test != nullptr ? nlohmann::json(test->step_cap) : nlohmann::json();
    if (!trajectory.empty()) {
      j["trajectory_steps"] = trajectory.size() - 1;
      j["trajectory_reaches_goal"] = domain->IsGoal(trajectory.back());
    }
    if (flags.history) {
      // The learning curve: each iteration's greedy policy scored against the exact solution.
      nlohmann::json history = nlohmann::json::array();
      for (std::size_t i = 0; i < r.history.size(); ++i) {
        const Lspi::Iteration& h = r.history[i];
        const PolicyMetrics& m = r.iteration_metrics[i];
        history.push_back({{"weight_change", h.weight_change},
                           {"policy_changes", h.policy_changes},
                           {"rank", h.lstd.rank},
                           {"condition_estimate", h.lstd.condition_estimate},
                           {"fallback_used", h.lstd.fallback_used},
                           {"mse", m.mse},
                           {"fraction_optimal", m.fraction_optimal}});
      }
      j["history"] = std::move(history);
    }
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
  if (test != nullptr) {
    std::cout << fmt::format("success rate {:.4f} over {} test starts ({}, step cap {})\n",
                             r.metrics.success_rate, r.metrics.test_starts, test->kind,
                             test->step_cap);
  }
  if (!trajectory.empty()) {
    std::cout << fmt::format(
        "trajectory from {}: {} moves, {}; wrote {}\n", flags.trajectory_from,
        trajectory.size() - 1,
        domain->IsGoal(trajectory.back()) ? "reaches a goal" : "does not reach a goal",
        flags.trajectory_out);
  }
  if (flags.history) {
    std::cout << "iteration  weight_change  policy_changes  rank  condition  fallback\n";
    for (std::size_t i = 0; i < r.history.size(); ++i) {
      const auto& h = r.history[i];
      std::cout << fmt::format("{:9}  {:13.4g}  {:14}  {:4}  {:9.3g}  {}\n", i + 1, h.weight_change,
                               h.policy_changes, h.lstd.rank, h.lstd.condition_estimate,
                               h.lstd.fallback_used ? h.lstd.fallback_reason : "-");
    }
  }
  for (const std::string& w : r.warnings) std::cout << "warning: " << w << '\n';
  if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  if (!flags.weights_out.empty()) std::cout << "wrote " << flags.weights_out << '\n';
}

}  // namespace

void AddLspiCommand(CLI::App& app) {
  auto flags = std::make_shared<LspiFlags>();
  CLI::App* command = app.add_subcommand(
      "lspi",
      "Learn a policy by LSPI with one basis; score it against the exact solution (finite "
      "domains) or the domain's test (continuous states: --continuous-samples or --domain "
      "khepera:PATH)");
  flags->domain.Add(command, false, true);
  flags->sampling.Add(command);
  AddGammaOption(command, flags->gamma);
  command
      ->add_option("--trajectory-from", flags->trajectory_from,
                   "Start of --trajectory-out: a state id or a path example of the domain (the "
                   "arm's A, B)")
      ->capture_default_str();
  command->add_option("--trajectory-out", flags->trajectory_out,
                      "CSV of the greedy policy's path from --trajectory-from: step,state, the "
                      "coordinates, is_goal, and the domain's pose columns");
  command
      ->add_option("--basis", flags->basis,
                   "ggk, ggk-copy (GGK': uniform centers, copy), ogk, gle, dw, tabular, or a peer "
                   "basis with its parameters: fourier[:order=3,coupling=full|independent], "
                   "poly[:degree=2], tiles[:tilings=8,tiles=8,offsets=asymmetric|uniform,"
                   "hash_size=0], rbf-grid[:grid=5,sigma=0.2,constant=true] (on continuous "
                   "states only ggk, ogk and the peer bases)")
      ->capture_default_str()
      ->check(BasisChoice());
  command->add_option("--kernels", flags->kernels, "Number of state functions p (k = 4 p features)")
      ->capture_default_str()
      ->check(Rule(BasisOptions::kKernelsRule));
  command->add_option("--sigma", flags->sigma, "Gaussian width")
      ->capture_default_str()
      ->check(Rule(kKernelWidthRule));
  AddDwConstructionOption(command, flags->dw_construction);
  command
      ->add_option("--support", flags->support,
                   "Compact support C of ogk and ggk: kernels are 0 beyond C sigma (along the "
                   "graph for ggk) and features are sparse; default: full support")
      ->check(Rule(kKernelSupportRule));
  command->add_flag("--quiet", flags->quiet, "No progress lines on stderr");
  command
      ->add_option("--progress-after", flags->progress_after,
                   "Seconds after which LSPI prints one progress line per iteration on stderr, and "
                   "a DW basis one per level "
                   "(iteration, ||dw||, policy changes, solver, elapsed)")
      ->capture_default_str()
      ->check(Between(0.0, 1e6));
  command
      ->add_option("--center-strategy", flags->center_strategy,
                   "goals-uniform (default; uniform for ggk-copy), uniform, evenly-spaced, "
                   "goals-farthest")
      ->check(CLI::IsMember({"goals-uniform", "uniform", "evenly-spaced", "goals-farthest"}));
  command
      ->add_option("--extension", flags->extension,
                   "copy or shift (default: shift for ggk, copy otherwise)")
      ->check(CLI::IsMember(EnumNames(kActionExtensionNames)));
  command
      ->add_option("--solver", flags->solver,
                   "LSTD-Q solver: auto (dense-qr for dense bases; sparse-lu, sparse-qr or "
                   "bicgstab for sparse ones), dense-qr, dense-lu, sparse-lu, sparse-qr, bicgstab")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kLinearSolverTypeNames)));
  command
      ->add_option("--rank-tolerance", flags->rank_tolerance,
                   "Relative pivot under which LSTD-Q's A counts as rank deficient (the "
                   "minimum-norm solution is then used); numpy's lstsq uses about 1e-14")
      ->capture_default_str()
      ->check(Rule(LstdQ::kRankToleranceRule));
  command->add_option("--weights-out", flags->weights_out,
                      "Finite domains: CSV feature,action,kernel,weight of the final weights");
  command->add_option("--ridge", flags->ridge, "Ridge lambda >= 0")
      ->capture_default_str()
      ->check(Rule(LstdQ::kRidgeRule));
  command->add_option("--form", flags->form, "fixed-point or bellman-residual")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kLstdFormNames)));
  command
      ->add_option("--graph-method", flags->graph_method,
                   "Finite domains: how the sample graph is built: naive (every observed "
                   "transition, the paper's), min-count:K, min-share:Q, neg-log-p or prune:R[:K] "
                   "(docs/robust-graphs.md)")
      ->capture_default_str();
  command->add_option("--max-iterations", flags->max_iterations, "LSPI iteration cap")
      ->capture_default_str()
      ->check(Rule(Lspi::kMaxIterationsRule));
  command->add_option("--out", flags->out,
                      "CSV per state: state,x,y (theta1,theta2 for the "
                      "arm),is_goal,v_star,v_hat,policy,optimal_policy,action_optimal,error "
                      "(|v_hat - v_star|),q_<action>...");
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->add_flag("--history", flags->history, "Print LSPI's per-iteration history");
  command->add_option("--continuous-samples", flags->continuous_samples,
                      "Continuous sample CSV (s0..s{d-1},a,r,t0..t{d-1},terminal): train from "
                      "this file alone (no --domain needed)");
  command
      ->add_option("--actions", flags->actions,
                   "Continuous samples: the number of actions (default: the largest index + 1; "
                   "a file that uses more is refused)")
      ->check(IntegerIn(1, 1024));
  command
      ->add_option("--discretize", flags->discretize,
                   "Continuous states: som (default size 5 sqrt(n) units), som:ROWSxCOLUMNS or "
                   "kmeans:K")
      ->capture_default_str();
  command->add_option("--model-out", flags->model_out,
                      "Continuous states: write the learned model (JSON, read by ggk policy)");
  command->add_option("--q-out", flags->q_out,
                      "Continuous states: CSV row,action,q_<action>... of Q-hat at every "
                      "sample's s (the table ggk policy writes for the same states)");
  command->add_option("--test-domain", flags->test_domain,
                      "Continuous states: run the policy test of this domain (khepera:PATH with "
                      "a start), for example another arena than the training one");
  command
      ->add_option("--trajectory-steps", flags->trajectory_steps,
                   "Continuous states: steps of --trajectory-out from the test start (default: "
                   "the test's step cap); collisions stop a move, not the run (map building)")
      ->check(IntegerIn(1, 1000000));
  command->add_option("--reference", flags->reference,
                      "Continuous testbeds: a grid reference of the --domain (ggk reference "
                      "--out) with the same --gamma; reports the MSE of V-hat = max_a Q-hat "
                      "against its V* on the evaluation states");
  command
      ->add_option("--eval-states", flags->eval_states,
                   "With --reference: how many of the domain's fixed evaluation states")
      ->capture_default_str()
      ->check(IntegerIn(1, 10'000'000));
  command
      ->add_option("--threads", flags->threads,
                   "Continuous states: threads of the feature computations (0 = all); "
                   "results do not depend on it")
      ->capture_default_str()
      ->check(IntegerIn(0, 1024));
  command->callback([flags, command] {
    flags->given = GivenOptions(*command);
    Run(*flags);
  });
}

}  // namespace ggk::cli
