#include "ggk/validation/continuous_trial.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>

#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/core/stopwatch.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/state_space_domain.h"
#include "ggk/graph/components.h"
#include "ggk/graph/unit_split.h"
#include "ggk/solvers/continuous_lspi.h"
#include "ggk/solvers/lstdq.h"
#include "ggk/validation/continuous_rollout.h"
#include "ggk/validation/trial_diagnostics.h"

namespace ggk {

UnitGraph BuildUnitGraphOf(const ContinuousSampleSet& samples, const DiscretizationOptions& options,
                           bool split) {
  const auto t = static_cast<Eigen::Index>(samples.size());
  // The SOM sees every observed state: each s and each s'.
  PointIndex::PointMatrix data(2 * t, samples.dimension());
  data.topRows(t) = samples.states();
  data.bottomRows(t) = samples.next_states();
  UnitGraph result;
  Stopwatch watch;
  // Consecutive samples share states (s'_i = s_{i+1} within a series) and many states repeat
  // (all sensors 0): the SOM trains on the distinct states, each weighted by its count.
  Eigen::VectorXd counts;
  std::vector<int> row_of;
  const PointIndex::PointMatrix distinct = DistinctRows(data, &counts, &row_of);
  // Each of the 2 t states counts half: the weights add up to the t samples, so the default SOM
  // size is the paper's 5 sqrt(t) (24 x 29 for 20,000 samples).
  counts *= 0.5;
  result.discretization = Discretize(distinct, options, &counts);
  result.discretize_ms = watch.ElapsedMs();
  watch.Restart();
  const auto assign = [&] {
    const PointIndex index(result.discretization.units);
    const std::vector<int> unit_of = index.NearestAll(distinct, nullptr, options.num_threads);
    result.from.clear();
    result.to.clear();
    for (Eigen::Index i = 0; i < t; ++i) {
      result.from.push_back(unit_of[static_cast<std::size_t>(row_of[static_cast<std::size_t>(i)])]);
      result.to.push_back(
          unit_of[static_cast<std::size_t>(row_of[static_cast<std::size_t>(t + i)])]);
    }
  };
  assign();
  if (split) {
    UnitSplit parts = SplitStraddlingUnits(result.discretization.units, samples.states(),
                                           samples.next_states(), result.from, result.to);
    result.splits = parts.splits;
    result.parent = std::move(parts.parent);
    result.split_records = std::move(parts.records);
    result.discretization.units = std::move(parts.units);
    assign();
  }
  result.graph = BuildUnitGraph(result.discretization.units, result.from, result.to);
  for (NodeId u = 0; u < result.graph.num_nodes(); ++u) {
    const auto heads = result.graph.Neighbors(u);
    const auto weights = result.graph.Weights(u);
    for (std::size_t e = 0; e < heads.size(); ++e) {
      if (u < heads[e]) result.edges.push_back({u, heads[e], weights[e]});
    }
  }
  std::vector<int> sizes;
  ComponentLabels(result.graph, &sizes);
  result.components = static_cast<int>(sizes.size());
  result.largest_component = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  result.graph_ms = watch.ElapsedMs();
  return result;
}

std::vector<int> RandomUnits(int units, int p, Rng& rng) {
  if (p < 1 || p > units) {
    throw InvalidArgument(
        fmt::format("{} kernels on {} units: the number of kernels must be in "
                    "[1, {}]",
                    p, units, units));
  }
  std::vector<int> all(static_cast<std::size_t>(units));
  std::iota(all.begin(), all.end(), 0);
  // A partial Fisher-Yates shuffle: the first p entries are a uniform draw without replacement.
  for (int i = 0; i < p; ++i) {
    const auto j = static_cast<std::size_t>(
        i + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(units - i))));
    std::swap(all[static_cast<std::size_t>(i)], all[j]);
  }
  all.resize(static_cast<std::size_t>(p));
  return all;
}

MemoryEstimate ContinuousPipelineMemory(const ContinuousSampleSet& samples,
                                        const ContinuousMethodSpec& method,
                                        const DiscretizationOptions& discretization) {
  const double t = static_cast<double>(samples.size());
  const double units =
      discretization.method == DiscretizationMethod::kSom && discretization.rows > 0
          ? static_cast<double>(discretization.rows) * discretization.columns
      : discretization.method == DiscretizationMethod::kKMeans && discretization.clusters > 0
          ? discretization.clusters
          : 5.0 * std::sqrt(t);
  if (PeerBasisSpec::IsPeer(method.basis)) {
    const double p = method.peer.NumFeatures(samples.dimension());
    const double k = p * samples.num_actions();
    if (method.basis == BasisType::kTileCoding) {
      const double tilings = method.peer.tilings;
      // A's rows couple a tile with the tiles its samples and successors share a row with.
      return MemoryEstimate()
          .Add("the sparse features at s and s_next", 2 * t * tilings, 12)
          .Add(LstdQ::Memory(k, true, std::min(k * k, 4.0 * tilings * k)));
    }
    return MemoryEstimate()
        .Add("the features at s and s_next", t * p, 2 * sizeof(double))
        .Add(LstdQ::Memory(k, false));
  }
  const double p = method.kernels;
  const double k = p * samples.num_actions();
  return MemoryEstimate()
      .Add("the features at s and s_next and their distances", t * p, 3 * sizeof(double))
      .Add("the units' distances to the centers", units * p, sizeof(double))
      .Add("the unit graph and the assignments", t + units, 2 * sizeof(double))
      .Add(LstdQ::Memory(k, false));
}

ReferenceValues ReferenceValuesOf(const GridReference& reference, const StateSpaceDomain& domain,
                                  int count) {
  const std::vector<Eigen::VectorXd> states = domain.EvaluationStates(count);
  ReferenceValues out;
  out.states.resize(static_cast<Eigen::Index>(states.size()), domain.dimension());
  out.values.resize(static_cast<Eigen::Index>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    out.states.row(static_cast<Eigen::Index>(i)) = states[i].transpose();
    out.values[static_cast<Eigen::Index>(i)] = reference.Value(states[i]);
  }
  return out;
}

double ReferenceMse(const ContinuousModel& model, const ReferenceValues& reference, int threads,
                    double* max_error) {
  const Eigen::MatrixXd q = model.QValues(reference.states, threads);
  const Eigen::VectorXd error = q.rowwise().maxCoeff() - reference.values;
  if (max_error != nullptr) *max_error = error.size() > 0 ? error.cwiseAbs().maxCoeff() : 0.0;
  return error.size() > 0 ? error.squaredNorm() / static_cast<double>(error.size()) : 0.0;
}

StateBox SampleBox(const ContinuousSampleSet& samples) {
  PointIndex::PointMatrix all(2 * static_cast<Eigen::Index>(samples.size()), samples.dimension());
  all.topRows(static_cast<Eigen::Index>(samples.size())) = samples.states();
  all.bottomRows(static_cast<Eigen::Index>(samples.size())) = samples.next_states();
  return StateBox::Of(all);
}

std::optional<StateBox> DomainBox(const ContinuousDomain& domain, const Eigen::VectorXd& scale) {
  const auto* box = dynamic_cast<const StateSpaceDomain*>(&domain);
  if (box == nullptr) return std::nullopt;
  StateBox out{box->lower(), box->upper()};
  if (scale.size() > 0) {
    out.low = out.low.cwiseQuotient(scale);
    out.high = out.high.cwiseQuotient(scale);
  }
  return out;
}

Eigen::VectorXd DefaultStateScale(const ContinuousDomain& domain) {
  if (const auto* box = dynamic_cast<const StateSpaceDomain*>(&domain))
    return box->upper() - box->lower();
  return Eigen::VectorXd();
}

ContinuousSampleSet ScaleStates(const ContinuousSampleSet& samples, const Eigen::VectorXd& scale) {
  if (scale.size() != samples.dimension() || !scale.allFinite() || !(scale.array() > 0.0).all()) {
    throw InvalidArgument(
        fmt::format("a state scale needs {} positive finite numbers, one per state component",
                    samples.dimension()));
  }
  ContinuousSampleSet out(samples.dimension(), samples.num_actions());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out.Add(samples.state(i).cwiseQuotient(scale), samples.action(i), samples.reward(i),
            samples.next_state(i).cwiseQuotient(scale), samples.terminal(i));
  }
  return out;
}

ContinuousPipelineResult LearnContinuousFromSamples(const ContinuousSampleSet& raw_samples,
                                                    const ContinuousMethodSpec& method,
                                                    const ContinuousPipelineOptions& options) {
  std::optional<ContinuousSampleSet> scaled_samples;
  if (options.state_scale.size() > 0)
    scaled_samples = ScaleStates(raw_samples, options.state_scale);
  const ContinuousSampleSet& samples = scaled_samples ? *scaled_samples : raw_samples;
  std::vector<std::string> actions = options.action_names;
  std::vector<std::string> states = options.state_names;
  if (actions.empty()) {
    for (ActionId a = 0; a < samples.num_actions(); ++a) actions.push_back(fmt::format("a{}", a));
  }
  if (states.empty()) {
    for (int k = 0; k < samples.dimension(); ++k) states.push_back(fmt::format("s{}", k));
  }
  if (static_cast<int>(actions.size()) != samples.num_actions() ||
      static_cast<int>(states.size()) != samples.dimension()) {
    throw InvalidArgument(fmt::format(
        "{} action names and {} state names for samples with {} actions and {} components",
        actions.size(), states.size(), samples.num_actions(), samples.dimension()));
  }
  DiscretizationOptions discretization = DiscretizationFromString(options.discretize);
  discretization.seed = options.seed;
  discretization.num_threads = method.num_threads;
  ContinuousPipelineMemory(samples, method, discretization).Check("the continuous pipeline");
  ContinuousPipelineResult out;
  if (PeerBasisSpec::IsPeer(method.basis)) {
    out.learning = LearnContinuous(samples, out.units, method, out.centers, options.gamma,
                                   std::move(actions), std::move(states), options.state_scale);
    return out;
  }
  out.units = BuildUnitGraphOf(samples, discretization, options.split_units);
  const int k = static_cast<int>(out.units.discretization.units.rows());
  Rng center_rng = Rng::ForStream(options.seed, 0, StreamPurpose::kCenters);
  out.centers = RandomUnits(k, method.kernels, center_rng);
  out.learning = LearnContinuous(samples, out.units, method, out.centers, options.gamma,
                                 std::move(actions), std::move(states), options.state_scale);
  return out;
}

ContinuousLearning LearnWithBasis(const ContinuousSampleSet& samples,
                                  std::shared_ptr<const ContinuousBasis> basis,
                                  const Lspi::Options& lspi_options, int num_threads, double gamma,
                                  std::vector<std::string> action_names,
                                  std::vector<std::string> state_names,
                                  const Eigen::VectorXd& state_scale, const UnitGraph* units) {
  GGK_CHECK(basis != nullptr);
  if (static_cast<int>(action_names.size()) != samples.num_actions()) {
    throw InvalidArgument(
        fmt::format("{} action names for {} actions", action_names.size(), samples.num_actions()));
  }
  ContinuousLearning result;
  result.num_features = basis->num_features();
  Stopwatch watch;
  const ContinuousLspi lspi(lspi_options);
  ContinuousLspi::Result learned;
  if (basis->is_sparse()) {
    const SparseBasisValues features = basis->SparseFeatures(samples.states(), num_threads);
    const SparseBasisValues next_features =
        basis->SparseFeatures(samples.next_states(), num_threads);
    result.basis_ms = watch.ElapsedMs();
    result.feature_nonzeros = features.nonZeros();
    watch.Restart();
    learned = lspi.Run(features, next_features, samples, gamma, &result.lspi);
    result.lspi_ms = watch.ElapsedMs();
    result.sample_q = ContinuousLspi::QValues(features, learned.weights, samples.num_actions());
    result.unvisited_features = learned.unvisited_features;
  } else {
    const Eigen::MatrixXd features = basis->Features(samples.states(), num_threads);
    const Eigen::MatrixXd next_features = basis->Features(samples.next_states(), num_threads);
    result.basis_ms = watch.ElapsedMs();
    result.feature_nonzeros = features.size();
    watch.Restart();
    learned = lspi.Run(features, next_features, samples, gamma, &result.lspi);
    result.lspi_ms = watch.ElapsedMs();
    result.sample_q = ContinuousLspi::QValues(features, learned.weights, samples.num_actions());
  }
  for (double r : samples.rewards()) result.rewarded_samples += r != 0.0 ? 1 : 0;
  if (!result.lspi.history.empty()) {
    result.rank = result.lspi.history.back().lstd.rank;
    result.condition_estimate = result.lspi.history.back().lstd.condition_estimate;
  }
  for (const Lspi::Iteration& it : result.lspi.history)
    result.fallback_used = result.fallback_used || it.lstd.fallback_used;
  RunDiagnostics diagnostics;
  DiagnoseLstd(result.lspi, &diagnostics);
  if (result.rewarded_samples == 0) {
    diagnostics.Add("no-reward",
                    "no sample has a non-zero reward: Q-hat is 0 and the policy arbitrary");
  }
  if (result.unvisited_features > 0) {
    diagnostics.Add("unvisited-features",
                    fmt::format("{} of the {} state functions are 0 at every sampled state (tiles "
                                "no sample visits): LSPI ran without them and their weights are 0",
                                result.unvisited_features, result.num_features));
  }
  if (units != nullptr && units->components > 1) {
    diagnostics.Add("graph-disconnected",
                    fmt::format("the unit graph has {} components (largest {} of {} units): GGK "
                                "kernels are 0 across them",
                                units->components, units->largest_component,
                                units->discretization.units.rows()));
  }
  result.flags = std::move(diagnostics.flags);
  result.warnings = std::move(diagnostics.warnings);
  result.model = std::make_shared<const ContinuousModel>(
      std::move(basis), learned.weights, std::move(action_names), std::move(state_names),
      units != nullptr ? units->edges : std::vector<Arc>(),
      units != nullptr ? units->discretization : Discretization(), gamma, state_scale);
  return result;
}

ContinuousLearning LearnContinuous(const ContinuousSampleSet& samples, const UnitGraph& units,
                                   const ContinuousMethodSpec& method,
                                   const std::vector<int>& centers, double gamma,
                                   std::vector<std::string> action_names,
                                   std::vector<std::string> state_names,
                                   const Eigen::VectorXd& state_scale) {
  if (PeerBasisSpec::IsPeer(method.basis)) {
    if (method.peer.type != method.basis) {
      throw InvalidArgument(fmt::format("the {} method has the parameters of {}",
                                        ToString(method.basis), ToString(method.peer.type)));
    }
    const Stopwatch watch;
    std::shared_ptr<const ContinuousBasis> basis =
        method.peer.Create(method.box ? *method.box : SampleBox(samples));
    const double create_ms = watch.ElapsedMs();
    ContinuousLearning result =
        LearnWithBasis(samples, std::move(basis), method.lspi, method.num_threads, gamma,
                       std::move(action_names), std::move(state_names), state_scale);
    result.basis_ms += create_ms;
    return result;
  }
  const Stopwatch watch;
  const PointIndex::PointMatrix& u = units.discretization.units;
  auto basis = std::make_shared<const ContinuousKernelBasis>(
      method.basis == BasisType::kGeodesicGaussian
          ? ContinuousKernelBasis::Geodesic(units.graph, u, centers, method.sigma)
          : ContinuousKernelBasis::Ordinary(u, centers, method.sigma));
  const double create_ms = watch.ElapsedMs();
  double unreachable_fraction = 0.0;
  if (method.basis == BasisType::kGeodesicGaussian) {
    const Eigen::MatrixXd& d = basis->center_distances();
    Eigen::Index unreachable = 0;
    for (Eigen::Index i = 0; i < d.size(); ++i) unreachable += std::isinf(d.data()[i]) ? 1 : 0;
    unreachable_fraction = static_cast<double>(unreachable) / static_cast<double>(d.size());
  }
  ContinuousLearning result =
      LearnWithBasis(samples, std::move(basis), method.lspi, method.num_threads, gamma,
                     std::move(action_names), std::move(state_names), state_scale, &units);
  result.basis_ms += create_ms;
  result.unreachable_fraction = unreachable_fraction;
  return result;
}

namespace {

// A continuous run's row: what every continuous table shows of a learning and its test.
TrialRecord ContinuousRecord(int trial, const std::string& method, const std::string& basis,
                             double sigma, int kernels, int num_actions,
                             const ContinuousLearning& learned, const ContinuousTestResult& test,
                             const ReferenceValues* reference) {
  TrialRecord r;
  r.trial = trial;
  r.goal = "none";
  r.method = method;
  r.basis = basis;
  r.extension = ToString(ActionExtension::kCopy);
  r.sigma = sigma;
  r.kernels = kernels;
  r.features = learned.num_features * num_actions;
  r.mse = r.fraction_optimal = r.fraction_locally_optimal =
      std::numeric_limits<double>::quiet_NaN();
  if (reference != nullptr) r.mse = ReferenceMse(*learned.model, *reference, 1);
  r.test_score = test.score;
  // The share of test runs that reached a terminal state without failing.
  r.success_rate =
      static_cast<double>(test.successes) / std::max<std::size_t>(1, test.scores.size());
  r.iterations = learned.lspi.iterations;
  r.termination = ToString(learned.lspi.termination);
  r.rank = learned.rank;
  r.fallback = learned.fallback_used;
  if (learned.condition_estimate >= 0.0) r.condition = learned.condition_estimate;
  r.flags = JoinFlags(learned.flags);
  r.basis_ms = learned.basis_ms;
  r.lspi_ms = learned.lspi_ms;
  return r;
}

}  // namespace

std::optional<ReferenceValues> ConfigReference(const ExperimentConfig& config,
                                               const ContinuousDomain& domain, int threads) {
  if (config.reference_resolution.empty()) return std::nullopt;
  const auto* box = dynamic_cast<const StateSpaceDomain*>(&domain);
  if (box == nullptr) {
    throw InvalidArgument(
        fmt::format("config '{}': reference_resolution needs a domain a grid reference exists for "
                    "(mountain-car, puddle-world, inverted-pendulum, acrobot, pinball), not {}",
                    config.name, config.domain));
  }
  GridReference::Options grid_options;
  grid_options.resolution = config.reference_resolution;
  grid_options.gamma = config.gamma;
  grid_options.num_threads = threads;
  const GridReference grid = GridReference::Compute(*box, grid_options);
  if (!grid.converged()) {
    throw NumericalError(fmt::format(
        "config '{}': the grid reference did not converge in {} sweeps (last change {:.3g})",
        config.name, grid.sweeps(), grid.residual()));
  }
  return ReferenceValuesOf(grid, *box, ExperimentConfig::kReferenceStates);
}

std::vector<TrialRecord> RunBasisTrials(
    const ExperimentConfig& config, const std::string& name,
    const std::function<std::shared_ptr<const ContinuousBasis>(const ContinuousSampleSet&)>& make,
    bool quick, const Lspi::Options& lspi) {
  if (!config.continuous()) {
    throw InvalidArgument(fmt::format(
        "config '{}': a basis of your own runs on continuous configs (finite domains: a peer "
        "spec or a family in the config)",
        config.name));
  }
  if (name.empty() || name.find_first_of(",\n\r\"") != std::string::npos)
    throw InvalidArgument("a method name must be non-empty, without commas, quotes or newlines");
  const std::unique_ptr<ContinuousDomain> domain =
      LoadContinuousDomain(config.domain, "", config.simulator);
  const std::unique_ptr<ContinuousDomain> test_domain =
      LoadContinuousDomain(config.test_domain, "", config.simulator);
  const std::optional<ReferenceValues> reference = ConfigReference(config, *domain, 1);
  std::vector<std::string> actions;
  for (ActionId a = 0; a < domain->num_actions(); ++a) actions.push_back(domain->ActionName(a));
  std::vector<TrialRecord> records;
  const int trials = quick ? config.quick_trials : config.trials;
  for (int trial = 0; trial < trials; ++trial) {
    const auto t = static_cast<std::uint64_t>(trial);
    for (const int budget : config.WalkBudgets()) {
      const Stopwatch run;
      RandomWalkSampler::Options sampling = config.sampling;
      sampling.num_walks = budget;
      Rng sampling_rng = Rng::ForStream(config.seed, t, StreamPurpose::kSampling);
      const ContinuousSampleSet samples = RandomWalkSampler(sampling).Sample(*domain, sampling_rng);
      const Stopwatch build;
      std::shared_ptr<const ContinuousBasis> basis = make(samples);
      if (basis == nullptr || basis->dimension() != samples.dimension()) {
        throw InvalidArgument(fmt::format("the basis of {} must take {}-dimensional states", name,
                                          samples.dimension()));
      }
      const double build_ms = build.ElapsedMs();
      const std::string basis_name = basis->name();
      ContinuousLearning learned = LearnWithBasis(samples, std::move(basis), lspi, 1, config.gamma,
                                                  actions, domain->StateNames());
      learned.basis_ms += build_ms;
      Rng test_rng = Rng::ForStream(config.seed, t, StreamPurpose::kTest);
      const ContinuousTestResult test =
          TestContinuousPolicy(*learned.model, *test_domain, test_rng);
      TrialRecord r =
          ContinuousRecord(trial, name, basis_name, 0.0, learned.num_features,
                           domain->num_actions(), learned, test, reference ? &*reference : nullptr);
      r.walks = budget;
      r.total_ms = run.ElapsedMs();
      records.push_back(std::move(r));
    }
  }
  return records;
}

std::vector<TrialRecord> RunContinuousTrial(const ExperimentConfig& config,
                                            const ContinuousDomain& domain,
                                            const ContinuousDomain& test_domain, int trial,
                                            const std::string& out_folder,
                                            const ReferenceValues* reference) {
  namespace fs = std::filesystem;
  const Stopwatch started;
  const auto t = static_cast<std::uint64_t>(trial);
  Rng sampling = Rng::ForStream(config.seed, t, StreamPurpose::kSampling);
  const Eigen::VectorXd scale = DefaultStateScale(domain);
  const ContinuousSampleSet samples = [&] {
    ContinuousSampleSet raw = RandomWalkSampler(config.sampling).Sample(domain, sampling);
    return scale.size() > 0 ? ScaleStates(raw, scale) : raw;
  }();
  // Units in the domain's own units, for the files and for the model's QValues.
  const auto unscaled = [&](const ContinuousKernelBasis::PointMatrix& points) {
    if (scale.size() == 0) return points;
    return ContinuousKernelBasis::PointMatrix(points.array().rowwise() * scale.transpose().array());
  };
  DiscretizationOptions discretization = DiscretizationFromString(config.discretize);
  discretization.seed = config.seed;
  discretization.trial = t;
  // Units only when a kernel method puts kernels on them.
  const bool any_kernels = std::any_of(
      config.methods.begin(), config.methods.end(),
      [](const MethodSweep& sweep) { return !PeerBasisSpec::IsPeer(sweep.method.basis.type); });
  const UnitGraph units = any_kernels ? BuildUnitGraphOf(samples, discretization) : UnitGraph();
  const std::optional<StateBox> box = DomainBox(domain, scale);
  // The split unit graph (graph method split), built once when a method asks for it.
  std::optional<UnitGraph> split_units;
  for (const MethodSweep& sweep : config.methods) {
    if (sweep.method.graph.method.kind == GraphMethod::Kind::kSplit && !split_units)
      split_units = BuildUnitGraphOf(samples, discretization, true);
  }
  const double shared_ms = started.ElapsedMs();
  const int k = static_cast<int>(units.discretization.units.rows());
  std::vector<std::string> actions;
  for (ActionId a = 0; a < domain.num_actions(); ++a) actions.push_back(domain.ActionName(a));
  const bool save = trial == 0 && !out_folder.empty();
  if (save && config.save_states && any_kernels) {
    fs::create_directories(fs::path(out_folder) / "states");
    WriteFileAtomically((fs::path(out_folder) / "states" / "units.csv").string(),
                        [&](std::ostream& o) {
                          o << "unit,row,column";
                          for (const std::string& name : domain.StateNames()) o << ',' << name;
                          o << '\n';
                          const Discretization& z = units.discretization;
                          const ContinuousKernelBasis::PointMatrix at = unscaled(z.units);
                          for (int u = 0; u < k; ++u) {
                            o << fmt::format("{},{},{}", u, u / z.columns, u % z.columns);
                            for (Eigen::Index x = 0; x < at.cols(); ++x)
                              o << fmt::format(",{}", at(u, x));
                            o << '\n';
                          }
                        });
    WriteFileAtomically((fs::path(out_folder) / "states" / "graph.csv").string(),
                        [&](std::ostream& o) {
                          o << "i,j,w\n";
                          for (const Arc& e : units.edges)
                            o << fmt::format("{},{},{}\n", e.tail, e.head, e.weight);
                        });
  }
  std::vector<TrialRecord> records;
  for (const MethodSweep& sweep : config.methods) {
    const bool split = sweep.method.graph.method.kind == GraphMethod::Kind::kSplit;
    const UnitGraph& graph = split ? *split_units : units;
    const int units_here = static_cast<int>(graph.discretization.units.rows());
    const bool peer = PeerBasisSpec::IsPeer(sweep.method.basis.type);
    for (double sigma : sweep.sigmas) {
      for (int kernels : sweep.kernels) {
        const Stopwatch run;
        Rng center_rng = Rng::ForStream(config.seed, t, StreamPurpose::kCenters);
        const std::vector<int> centers =
            peer ? std::vector<int>() : RandomUnits(units_here, kernels, center_rng);
        ContinuousMethodSpec method;
        method.name = sweep.method.name;
        method.basis = sweep.method.basis.type;
        method.kernels = kernels;
        method.sigma = sigma;
        method.peer = sweep.method.basis.peer;
        method.box = box;
        method.lspi = sweep.method.lspi;
        const ContinuousLearning learned = LearnContinuous(
            samples, graph, method, centers, config.gamma, actions, domain.StateNames(), scale);
        Rng test_rng = Rng::ForStream(config.seed, t, StreamPurpose::kTest);
        const ContinuousTestResult test =
            TestContinuousPolicy(*learned.model, test_domain, test_rng);
        // A peer basis' p follows from its parameters: the kernels column holds it.
        TrialRecord r = ContinuousRecord(trial, sweep.method.name, ToString(method.basis), sigma,
                                         peer ? learned.num_features : kernels,
                                         domain.num_actions(), learned, test, reference);
        r.graph_ms = peer ? 0.0 : graph.discretize_ms + graph.graph_ms;
        // The sampling and the SOM are shared by every run of the trial; each run is charged
        // them once, so total_ms is what one run from scratch costs.
        r.total_ms = shared_ms + run.ElapsedMs();
        records.push_back(r);
        const std::string label = fmt::format("{}_s{}_p{}", sweep.method.name, sigma, kernels);
        if (save && config.save_states && !peer) {
          const ContinuousKernelBasis::PointMatrix at = unscaled(graph.discretization.units);
          WriteFileAtomically(
              (fs::path(out_folder) / "states" / (label + ".csv")).string(),
              [&](std::ostream& o) { WriteGreedyTable(o, actions, learned.model->QValues(at)); });
        }
        if (save && config.trajectory_steps > 0) {
          fs::create_directories(fs::path(out_folder) / "trajectories");
          Rng rollout = Rng::ForStream(config.seed, t, StreamPurpose::kRollout);
          std::unique_ptr<ContinuousEpisode> episode = test_domain.ResetToTestStart(rollout);
          const std::vector<ContinuousStep> steps = FollowContinuousPolicy(
              *learned.model, *episode, config.trajectory_steps, false, rollout);
          WriteContinuousTrajectory(
              (fs::path(out_folder) / "trajectories" / (label + ".csv")).string(), test_domain,
              *learned.model, steps);
        }
      }
    }
  }
  return records;
}

}  // namespace ggk
