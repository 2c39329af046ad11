#include "ggk/validation/tuned_trial.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ggk/bases/center_selection.h"
#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/kernel_distances.h"
#include "ggk/core/error.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/merged_transitions.h"
#include "ggk/core/stopwatch.h"
#include "ggk/solvers/estimated_policy_value.h"
#include "ggk/solvers/width_search.h"

namespace ggk {
double TunedTrialResult::median_sigma() const {
  GGK_CHECK(!sigmas.empty());
  std::vector<double> sorted = sigmas;
  std::sort(sorted.begin(), sorted.end());
  return sorted[sorted.size() / 2];
}

bool TunesCompactSupport(const WidthTuner::Options& tuning) {
  return tuning.objective == WidthObjective::kPolicyValue && !tuning.per_kernel;
}

TunedTrialResult RunTunedTrial(const MethodSpec& method, const WidthTuner::Options& tuning,
                               const Domain& domain, const SampleSet& samples,
                               const ExactSolution& exact, double gamma, std::uint64_t seed,
                               std::uint64_t trial, int max_rounds,
                               const std::vector<double>& scan) {
  const BasisType type = method.basis.type;
  const double support = method.basis.support;
  if (support != kFullSupport && !TunesCompactSupport(tuning)) {
    throw InvalidArgument(
        fmt::format("a compact support (C = {}) is tuned by policy-value with one width only: {} "
                    "differentiates full kernels",
                    support,
                    tuning.objective != WidthObjective::kPolicyValue
                        ? ToString(tuning.objective)
                        : "the per-kernel refinement (" + ToString(tuning.refine_objective) + ")"));
  }
  if (type != BasisType::kGeodesicGaussian && type != BasisType::kOrdinaryGaussian) {
    throw InvalidArgument(fmt::format("width tuning needs ggk or ogk, not {}", ToString(type)));
  }
  if (max_rounds < 1)
    throw InvalidArgument(fmt::format("max_rounds = {} must be >= 1", max_rounds));
  for (const double sigma : scan) {
    if (!(sigma > 0.0)) throw InvalidArgument(fmt::format("scan width {} must be > 0", sigma));
  }
  const Stopwatch started;
  const Graph graph = BuildSampleGraph(samples, domain, method.graph);
  const double graph_ms = started.ElapsedMs();
  const Stopwatch basis_started;
  Rng center_rng = Rng::ForStream(seed, trial, StreamPurpose::kCenters);
  CenterOptions centers = method.basis.centers;
  centers.num_centers = method.basis.num_features;
  const std::vector<StateId> chosen = SelectCenters(centers, domain, graph, center_rng);
  const int n = domain.num_states();
  const int p = static_cast<int>(chosen.size());
  const Eigen::MatrixXd distances =
      type == BasisType::kGeodesicGaussian
          ? GeodesicDistances(graph, chosen, method.basis.ggk.distances())
          : EuclideanDistances(domain, chosen);
  const EstimatedModel model(samples, n, domain.num_actions());
  const double basis_ms = basis_started.ElapsedMs();
  WidthTuner::Problem problem;
  problem.distances = &distances;
  problem.extension = method.extension;
  problem.model = &model;
  problem.samples = &samples;
  problem.domain = &domain;
  problem.exact = &exact;
  problem.gamma = gamma;
  // With a compact support, the cut kernels of `ggk lspi --support C`: the basis cuts at
  // C sigma_j itself, so every width takes the same list of every reachable state's distance in
  // the full table (the values a bounded search returns, bit for bit).
  KernelNeighbourhoods within;
  if (support != kFullSupport) {
    within.num_states = n;
    within.columns.resize(static_cast<std::size_t>(p));
    for (int j = 0; j < p; ++j) {
      for (int s = 0; s < n; ++s) {
        if (std::isfinite(distances(s, j)))
          within.columns[static_cast<std::size_t>(j)].push_back(
              {static_cast<NodeId>(s), distances(s, j)});
      }
    }
  }
  const auto learn = [&](const std::vector<double>& sigmas) {
    std::vector<double> widths = sigmas.size() == 1 ? std::vector<double>(p, sigmas[0]) : sigmas;
    const auto basis =
        support == kFullSupport
            ? std::make_shared<GaussianKernelBasis>(type, distances, widths, chosen)
            : std::make_shared<GaussianKernelBasis>(type, within, widths, chosen, support);
    const StateActionBasis features(basis, domain.num_actions(), method.extension, &model);
    return LearnAndScore(method, features, domain, samples, exact, gamma);
  };

  if (tuning.objective == WidthObjective::kPolicyValue) {
    // Policy-aware: each width's greedy LSPI policy scored on the model the samples estimate; a
    // search over log sigma, since the score jumps where the policy changes.
    tuning.Validate();
    if (!scan.empty()) {
      throw InvalidArgument(
          "a scan shows a Ceres objective's landscape; policy-value lists every width it tried "
          "instead");
    }
    const MergedTransitions merged = MergedTransitions::Of(samples);
    WidthSearchOptions search;
    search.min_sigma = tuning.min_sigma;
    search.max_sigma = tuning.max_sigma;
    std::vector<TrialResult> runs;
    const Stopwatch t0;
    const WidthSearchResult found = MaximizeOverLogWidth(
        [&](double sigma) {
          runs.push_back(learn({sigma}));
          return EstimatedPolicyValue::Of(merged, n, runs.back().lspi.policy, gamma).mean;
        },
        search);
    TunedTrialResult out;
    out.tune_ms = t0.ElapsedMs();
    out.sigmas = {found.sigma};
    out.rounds = 1;
    out.evaluations = static_cast<int>(found.tried.size());
    out.objective_before = found.tried.front().second;
    out.objective_after = found.score;
    out.scan = found.tried;
    out.ceres_report = fmt::format("policy-value search: {} LSPI runs over [{:g}, {:g}]",
                                   found.tried.size(), search.min_sigma, search.max_sigma);
    bool kept = false;
    for (std::size_t i = 0; i < found.tried.size() && !kept; ++i) {
      if (found.tried[i].first == found.sigma) {
        out.trial = std::move(runs[i]);
        kept = true;
      }
    }
    GGK_CHECK(kept);  // the search returns one of the widths it evaluated
    if (tuning.per_kernel) {
      // The differentiable part by Ceres: one width per kernel from the searched width, for its
      // greedy policy; the policy it yields must score at least as well to be kept.
      WidthTuner::Options refine = tuning;
      refine.objective = tuning.refine_objective;
      // The warm start below is the only start; the Ceres defaults may lie outside the bounds.
      refine.starts = {found.sigma};
      const WidthTuner tuner(refine);
      WidthTuner::Summary summary;
      const std::vector<double> from = {found.sigma};
      const std::vector<double> widths = tuner.Tune(problem, out.trial.lspi.policy, &summary, from);
      out.refined_sigmas = widths;
      TrialResult run = learn(widths);
      out.refined_score = EstimatedPolicyValue::Of(merged, n, run.lspi.policy, gamma).mean;
      out.evaluations += 1;
      out.ceres_report +=
          fmt::format("; per-kernel refinement by {} ({}): score {:.6g} {}",
                      ToString(refine.objective), summary.ceres_report, out.refined_score,
                      out.refined_score >= found.score ? "kept" : "not kept");
      if (out.refined_score >= found.score) {
        out.refined = true;
        out.sigmas = widths;
        out.objective_after = out.refined_score;
        out.trial = std::move(run);
      }
      out.tune_ms = t0.ElapsedMs();
    }
    out.trial.graph_ms = graph_ms;
    out.trial.basis_ms = basis_ms;
    out.trial.tuned_sigma = out.median_sigma();
    out.trial.tune_ms = out.tune_ms;
    out.trial.total_ms = started.ElapsedMs();
    return out;
  }

  WidthTuner::Options options = tuning;
  TunedTrialResult out;
  out.sigmas = {method.basis.sigma};
  TrialResult current = learn(out.sigmas);
  const WidthTuner tuner(options);
  double tune_ms = 0.0;
  std::vector<ActionId> tuned_for;
  for (int round = 0; round < max_rounds; ++round) {
    WidthTuner::Summary summary;
    tuned_for = current.lspi.policy;
    const Stopwatch t0;
    // Later rounds retune for a policy that changed little: one start, from the last widths.
    const std::vector<double> tuned =
        round == 0 ? tuner.Tune(problem, current.lspi.policy, &summary)
                   : tuner.Tune(problem, current.lspi.policy, &summary, out.sigmas);
    tune_ms += t0.ElapsedMs();
    out.evaluations += summary.evaluations;
    if (round == 0) out.objective_before = summary.objective_before;
    out.objective_after = summary.objective_after;
    out.ceres_report = summary.ceres_report;
    ++out.rounds;
    double moved = 0.0;
    for (std::size_t q = 0; q < tuned.size(); ++q) {
      const double previous = out.sigmas.size() == 1 ? out.sigmas[0] : out.sigmas[q];
      moved = std::max(moved, std::abs(tuned[q] - previous) / previous);
    }
    out.sigmas = tuned;
    current = learn(out.sigmas);
    if (moved < 0.01) break;
  }
  out.tune_ms = tune_ms;
  const int params = options.per_kernel ? p : 1;
  for (const double sigma : scan) {
    out.scan.emplace_back(
        sigma,
        tuner.Evaluate(problem, tuned_for, Eigen::VectorXd::Constant(params, std::log(sigma))));
  }
  out.trial = current;
  out.trial.graph_ms = graph_ms;
  out.trial.basis_ms = basis_ms;
  out.trial.tuned_sigma = out.median_sigma();
  out.trial.tune_ms = out.tune_ms;
  out.trial.total_ms = started.ElapsedMs();
  return out;
}

}  // namespace ggk
