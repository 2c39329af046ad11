// ggk lspi on continuous states (paper section 6.2): samples from a file or a continuous domain,
// a SOM or k-means graph, continuous GGK or OGK, LSPI; the model file, the domain's test and a
// roll-out.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/core/stopwatch.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/state_space_domain.h"
#include "ggk/validation/continuous_rollout.h"
#include "ggk/validation/continuous_trial.h"
#include "ggk/validation/grid_reference.h"
#include "lspi_flags.h"

namespace ggk::cli {
namespace {

nlohmann::json OptionalNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

void RunContinuousLspi(const LspiFlags& flags) {
  const Stopwatch started;
  const GraphMethod graph_method = GraphMethod::Parse(flags.graph_method);
  if (graph_method.kind != GraphMethod::Kind::kNaive &&
      graph_method.kind != GraphMethod::Kind::kSplit) {
    throw InvalidArgument(
        fmt::format("--graph-method {}: continuous states' unit graphs take naive or split "
                    "(docs/robust-graphs.md)",
                    flags.graph_method));
  }
  const bool peer = PeerBasisSpec::IsPeerSpec(flags.basis);
  if (flags.basis != "ggk" && flags.basis != "ogk" && !peer) {
    throw InvalidArgument(
        fmt::format("--basis {}: continuous states take ggk (Eq. 21) or ogk, the kernels on units, "
                    "or a peer basis (fourier, tiles, poly, rbf-grid)",
                    flags.basis));
  }
  if (peer) {
    for (const char* option : {"--discretize", "--graph-method", "--kernels", "--sigma"}) {
      if (flags.given.contains(option)) {
        throw InvalidArgument(fmt::format(
            "{} applies to ggk and ogk (kernels on units), not to --basis {} (a peer basis' "
            "size and width are in its spec)",
            option, Printable(flags.basis, 40)));
      }
    }
  }
  if (!flags.extension.empty() && flags.extension != "copy") {
    throw InvalidArgument(
        "--extension " + flags.extension +
        ": continuous states use the copy extension (Eq. 14); shift needs a finite model");
  }
  if (!flags.center_strategy.empty() && flags.center_strategy != "uniform") {
    throw InvalidArgument("--center-strategy " + flags.center_strategy +
                          ": continuous kernels sit on units drawn uniformly (uniform)");
  }
  if (!flags.weights_out.empty()) {
    throw InvalidArgument(
        "--weights-out is for finite domains; a continuous model's weights are in --model-out");
  }
  if (!flags.out.empty()) {
    throw InvalidArgument(
        "--out writes a per-state table of a finite domain; continuous states: --model-out and "
        "ggk policy");
  }
  if (!flags.sampling.samples.empty()) {
    throw InvalidArgument(
        "--samples reads finite-state samples (s,a,r,s_next,absorbing); continuous samples are "
        "read with --continuous-samples");
  }
  // The domain, when one is named: it supplies samples (unless a file does), names and a test.
  std::unique_ptr<ContinuousDomain> domain;
  if (!flags.domain.spec.empty()) {
    if (!flags.domain.continuous()) {
      throw InvalidArgument(
          fmt::format("--domain {} is finite; with --continuous-samples give a continuous domain "
                      "(khepera:PATH, mountain-car, ...) or none",
                      flags.domain.spec));
    }
    domain = flags.domain.LoadContinuous();
  }
  std::unique_ptr<ContinuousDomain> test_domain;
  if (!flags.test_domain.empty()) test_domain = LoadContinuousDomain(flags.test_domain);
  const ContinuousDomain* tester = test_domain ? test_domain.get() : domain.get();
  const bool testing = tester != nullptr && tester->test_protocol() != nullptr;
  if (!flags.test_domain.empty() && !testing) {
    throw InvalidArgument(fmt::format(
        "--test-domain {} has no test start (its file gives no \"start\")", flags.test_domain));
  }
  // The reference V* of a testbed, read before anything is learned so that a wrong file stops the
  // run at once.
  std::optional<GridReference> reference;
  const auto* state_space = dynamic_cast<const StateSpaceDomain*>(domain.get());
  if (!flags.reference.empty()) {
    if (state_space == nullptr) {
      throw InvalidArgument(
          "--reference needs a --domain that a grid reference exists for (mountain-car, "
          "puddle-world, inverted-pendulum, acrobot, pinball:PATH)");
    }
    reference = GridReference::ReadFile(flags.reference, *state_space);
    if (reference->gamma() != flags.gamma) {
      throw InvalidArgument(fmt::format(
          "--reference {} was computed with gamma {}, this run has --gamma {}: V-hat and V* "
          "would not be values of the same task",
          flags.reference, reference->gamma(), flags.gamma));
    }
  } else if (flags.given.contains("--eval-states")) {
    throw InvalidArgument("--eval-states applies with --reference");
  }
  if (!flags.trajectory_out.empty() && !testing) {
    throw InvalidArgument(
        "--trajectory-out on continuous states starts at a domain's test start: give "
        "--test-domain (a continuous domain with a test start), or a --domain with one");
  }

  const Stopwatch sampling_watch;
  ContinuousSampleSet samples =
      !flags.continuous_samples.empty()
          ? ContinuousSampleSet::ReadCsv(flags.continuous_samples, flags.actions)
          : [&] {
              if (!domain) throw InvalidArgument("ggk lspi needs --domain or --continuous-samples");
              RandomWalkSampler::Options protocol;
              protocol.num_walks = flags.sampling.walks;
              protocol.walk_length = flags.sampling.length;
              Rng rng = Rng::ForStream(flags.sampling.seed, 0, StreamPurpose::kSampling);
              return RandomWalkSampler(protocol).Sample(*domain, rng);
            }();
  const double sampling_ms = sampling_watch.ElapsedMs();
  const ContinuousDomain* named = domain ? domain.get() : tester;
  if (named != nullptr &&
      (named->dimension() != samples.dimension() || named->num_actions() < samples.num_actions())) {
    throw InvalidArgument(
        fmt::format("the samples have {}-dimensional states and {} actions; {} has {} and {}",
                    samples.dimension(), samples.num_actions(), named->name(), named->dimension(),
                    named->num_actions()));
  }
  if (named != nullptr && named->num_actions() > samples.num_actions()) {
    samples = [&] {
      ContinuousSampleSet wider(samples.dimension(), named->num_actions());
      for (std::size_t i = 0; i < samples.size(); ++i) {
        wider.Add(samples.state(i), samples.action(i), samples.reward(i), samples.next_state(i),
                  samples.terminal(i));
      }
      return wider;
    }();
  }
  ContinuousPipelineOptions pipeline;
  for (ActionId a = 0; named != nullptr && a < samples.num_actions(); ++a)
    pipeline.action_names.push_back(named->ActionName(a));
  if (named != nullptr) pipeline.state_names = named->StateNames();
  pipeline.discretize = flags.discretize;
  pipeline.split_units = graph_method.kind == GraphMethod::Kind::kSplit;
  pipeline.seed = flags.sampling.seed;
  pipeline.gamma = flags.gamma;
  if (named != nullptr) pipeline.state_scale = DefaultStateScale(*named);
  ContinuousMethodSpec method;
  if (peer) {
    method.peer = PeerBasisSpec::Parse(flags.basis);
    method.basis = method.peer.type;
    method.name = method.peer.ToString();
    // A testbed's own box (in the scaled coordinates); else the samples' range.
    if (named != nullptr) method.box = DomainBox(*named, pipeline.state_scale);
  } else {
    method.name = flags.basis == "ggk" ? "GGK" : "OGK";
    method.basis = BasisTypeFromString(flags.basis);
    method.kernels = flags.kernels;
    method.sigma = flags.sigma;
  }
  method.lspi.max_iterations = flags.max_iterations;
  method.lspi.lstd.solver = LinearSolverTypeFromString(flags.solver);
  method.lspi.lstd.ridge = flags.ridge;
  method.lspi.lstd.form = LstdFormFromString(flags.form);
  method.lspi.lstd.rank_tolerance = flags.rank_tolerance;
  method.num_threads = flags.threads;
  const ContinuousPipelineResult pipeline_result =
      LearnContinuousFromSamples(samples, method, pipeline);
  const UnitGraph& units = pipeline_result.units;
  const std::vector<int>& centers = pipeline_result.centers;
  const ContinuousLearning& learned = pipeline_result.learning;
  const std::vector<std::string>& action_names = learned.model->action_names();
  const int k = static_cast<int>(units.discretization.units.rows());
  if (!flags.model_out.empty()) learned.model->WriteFile(flags.model_out);
  if (!flags.q_out.empty()) {
    WriteFileAtomically(flags.q_out, [&](std::ostream& out) {
      WriteGreedyTable(out, learned.model->action_names(), learned.sample_q);
    });
  }

  ContinuousTestResult test;
  if (testing) {
    Rng rng = Rng::ForStream(flags.sampling.seed, 0, StreamPurpose::kTest);
    test = TestContinuousPolicy(*learned.model, *tester, rng);
  }
  // V-hat = max_a Q-hat against the reference's V* on the domain's fixed evaluation states.
  double reference_mse = 0.0;
  double reference_max_error = 0.0;
  Eigen::Index evaluated = 0;
  if (reference) {
    const ReferenceValues values = ReferenceValuesOf(*reference, *state_space, flags.eval_states);
    reference_mse = ReferenceMse(*learned.model, values, flags.threads, &reference_max_error);
    evaluated = values.values.size();
  }
  std::vector<ContinuousStep> trajectory;
  if (!flags.trajectory_out.empty()) {
    Rng rng = Rng::ForStream(flags.sampling.seed, 1, StreamPurpose::kTest);
    const int steps =
        flags.trajectory_steps > 0 ? flags.trajectory_steps : tester->test_protocol()->steps;
    std::unique_ptr<ContinuousEpisode> episode = tester->ResetToTestStart(rng);
    trajectory = FollowContinuousPolicy(*learned.model, *episode, steps, false, rng);
    WriteContinuousTrajectory(flags.trajectory_out, *tester, *learned.model, trajectory);
  }

  // Everything a reader must not miss about the numerics, in the output itself.
  const std::vector<std::string>& warnings = learned.warnings;
  const Discretization& z = units.discretization;
  const double total_ms = started.ElapsedMs();
  const Lspi::Summary& s = learned.lspi;
  if (flags.json) {
    const nlohmann::json null;
    nlohmann::json j{
        {"method", method.name},
        {"basis", learned.model->basis().name()},
        {"basis_spec", learned.model->basis().Describe()},
        {"extension", "copy"},
        {"kernels", peer ? null : nlohmann::json(flags.kernels)},
        {"state_features", learned.num_features},
        {"features", learned.num_features * samples.num_actions()},
        {"feature_nonzeros", learned.feature_nonzeros},
        {"sigma", peer ? null : nlohmann::json(flags.sigma)},
        {"samples", samples.size()},
        {"samples_file", flags.continuous_samples.empty()
                             ? nlohmann::json()
                             : nlohmann::json(flags.continuous_samples)},
        {"domain",
         flags.domain.spec.empty() ? nlohmann::json() : nlohmann::json(flags.domain.spec)},
        {"dimension", samples.dimension()},
        {"actions", action_names},
        {"seed", flags.sampling.seed},
        {"gamma", flags.gamma},
        {"discretization",
         peer ? null
              : nlohmann::json{{"method", EnumToString(kDiscretizationMethodNames, z.method)},
                               {"rows", z.rows},
                               {"columns", z.columns},
                               {"units", k},
                               {"graph_method", graph_method.ToString()},
                               {"split_units", units.splits},
                               {"iterations", z.iterations},
                               {"quantization_error", z.quantization_error},
                               {"topographic_error", OptionalNumber(z.topographic_error)}}},
        {"graph", peer ? null
                       : nlohmann::json{{"edges", units.edges.size()},
                                        {"components", units.components},
                                        {"largest_component", units.largest_component}}},
        {"centers", peer ? null : nlohmann::json(centers)},
        {"rewarded_samples", learned.rewarded_samples},
        {"unreachable_fraction", learned.unreachable_fraction},
        {"iterations", s.iterations},
        {"termination", ToString(s.termination)},
        {"rank", learned.rank},
        {"condition_estimate", learned.condition_estimate},
        {"fallback_used", learned.fallback_used},
        {"flags", learned.flags},
        {"max_abs_weight", learned.model->weights().cwiseAbs().maxCoeff()},
        {"solver", ToString(method.lspi.lstd.solver)},
        {"solver_used", s.history.empty() ? ToString(method.lspi.lstd.solver)
                                          : ToString(s.history.back().lstd.solver)},
        {"rank_tolerance", flags.rank_tolerance},
        {"warnings", warnings},
        {"sampling_ms", sampling_ms},
        {"discretize_ms", units.discretize_ms},
        {"graph_ms", units.graph_ms},
        {"basis_ms", learned.basis_ms},
        {"lspi_ms", learned.lspi_ms},
        {"total_ms", total_ms},
        {"model_out",
         flags.model_out.empty() ? nlohmann::json() : nlohmann::json(flags.model_out)}};
    if (testing) {
      j["test_domain"] = tester->name();
      j["test_score"] = test.score;
      j["test_scores"] = test.scores;
      j["test_failures"] = test.failures;
      j["test_successes"] = test.successes;
      j["test_mean_steps"] = test.mean_steps;
      j["test_steps"] = tester->test_protocol()->steps;
    }
    if (reference) {
      j["reference"] = {{"file", flags.reference},
                        {"resolution", reference->resolution()},
                        {"converged", reference->converged()},
                        {"evaluation_states", evaluated},
                        {"mse", reference_mse},
                        {"max_abs_error", reference_max_error}};
    }
    if (!trajectory.empty()) j["trajectory_steps"] = trajectory.size();
    std::cout << j.dump() << '\n';
    return;
  }
  if (peer) {
    std::cout << fmt::format(
        "{} on {} continuous samples ({}-dimensional, {} actions): {} functions per action, {} "
        "stored feature entries\n"
        "LSPI {} after {} iterations (rank {}, condition {:.3g}{}, solver {})\n"
        "time: sampling {:.1f} ms, basis {:.1f} ms, LSPI {:.1f} ms, total {:.1f} ms\n",
        method.name, samples.size(), samples.dimension(), samples.num_actions(),
        learned.num_features, learned.feature_nonzeros, ToString(s.termination), s.iterations,
        learned.rank, learned.condition_estimate,
        learned.fallback_used ? ", minimum-norm fallback used" : "",
        s.history.empty() ? "-" : ToString(s.history.back().lstd.solver), sampling_ms,
        learned.basis_ms, learned.lspi_ms, total_ms);
  } else {
    std::cout << fmt::format(
        "{} on {} continuous samples ({}-dimensional, {} actions): {} kernels on {} units ({}, "
        "{} x {}), sigma {}\n"
        "units: quantisation error {:.4g}, topographic error {}; graph: {} edges, {} components "
        "(largest {})\n"
        "LSPI {} after {} iterations (rank {}, condition {:.3g}{})\n"
        "time: sampling {:.1f} ms, discretisation {:.1f} ms, graph {:.1f} ms, basis {:.1f} ms, "
        "LSPI {:.1f} ms, total {:.1f} ms\n",
        method.name, samples.size(), samples.dimension(), samples.num_actions(), flags.kernels, k,
        EnumToString(kDiscretizationMethodNames, z.method), z.rows, z.columns, flags.sigma,
        z.quantization_error,
        std::isfinite(z.topographic_error) ? fmt::format("{:.4f}", z.topographic_error) : "-",
        units.edges.size(), units.components, units.largest_component, ToString(s.termination),
        s.iterations, learned.rank, learned.condition_estimate,
        learned.fallback_used ? ", minimum-norm fallback used" : "", sampling_ms,
        units.discretize_ms, units.graph_ms, learned.basis_ms, learned.lspi_ms, total_ms);
  }
  if (testing) {
    std::cout << fmt::format(
        "test in {}: mean score {:.2f} over {} runs of at most {} steps ({} failed, {} reached "
        "a terminal state, {:.1f} steps on average)\n",
        tester->name(), test.score, test.scores.size(), tester->test_protocol()->steps,
        test.failures, test.successes, test.mean_steps);
  }
  if (reference) {
    std::cout << fmt::format(
        "against the reference {} ({} grid): MSE of V-hat {:.4g} on {} evaluation states (largest "
        "error {:.4g})\n",
        flags.reference, fmt::join(reference->resolution(), "x"), reference_mse, evaluated,
        reference_max_error);
  }
  for (const std::string& w : warnings) std::cout << "warning: " << w << '\n';
  if (!flags.model_out.empty()) std::cout << "wrote " << flags.model_out << '\n';
  if (!flags.q_out.empty()) std::cout << "wrote " << flags.q_out << '\n';
  if (!trajectory.empty())
    std::cout << fmt::format("wrote {} ({} steps)\n", flags.trajectory_out, trajectory.size());
}

}  // namespace ggk::cli
