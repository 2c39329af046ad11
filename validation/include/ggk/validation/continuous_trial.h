#pragma once
/// \file
/// The continuous pipeline of paper section 6.2, from samples to a model: discretise the states
/// (SOM or k-means), build the unit graph from the transitions, put kernels on units, and run
/// LSPI with the continuous GGK (Eq. 21) or OGK copied over actions (Eq. 14).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ggk/bases/continuous_kernel_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/memory_estimate.h"
#include "ggk/core/random.h"
#include "ggk/graph/discretization.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/unit_split.h"
#include "ggk/solvers/continuous_model.h"
#include "ggk/solvers/lspi.h"
#include "ggk/validation/experiment_config.h"
#include "ggk/validation/grid_reference.h"
#include "ggk/validation/trial_table.h"

namespace ggk {

/// One continuous method: the kernel family, the number of kernels and their width, or a peer
/// basis (Fourier, tile coding, polynomial, RBF grid) with its parameters.
struct ContinuousMethodSpec {
  std::string name = "GGK";
  /// kGeodesicGaussian (Eq. 21), kOrdinaryGaussian, or a peer family (PeerBasisSpec::IsPeer).
  BasisType basis = BasisType::kGeodesicGaussian;
  int kernels = 100;
  double sigma = 1000.0;
  /// The peer family's parameters (peer.type == basis) and the box it scales the (possibly
  /// scaled) states into; no box: the samples' range.
  PeerBasisSpec peer;
  std::optional<StateBox> box;
  Lspi::Options lspi;
  /// Threads of the feature and nearest-unit computations; results do not depend on it.
  int num_threads = 1;
};

/// A sample set's units and the graph its transitions induce.
struct UnitGraph {
  Discretization discretization;
  Graph graph;
  /// The graph's edges, each once (i < j).
  std::vector<Arc> edges;
  /// The unit of each sample's s and s'.
  std::vector<int> from;
  std::vector<int> to;
  /// With split units (BuildUnitGraphOf's `split`): the discretisation's unit each unit came
  /// from (empty without), and how many units were split.
  std::vector<int> parent;
  int splits = 0;
  /// Each split, with its plane (SplitRecord), in the scaled coordinates of the samples.
  std::vector<SplitRecord> split_records;
  /// Connected components of the graph and the size of the largest.
  int components = 0;
  int largest_component = 0;
  double discretize_ms = 0.0;
  double graph_ms = 0.0;
};

/// Discretises the states and next states of `samples` together and builds the unit graph; with
/// `split`, first splits the units that straddle a thin obstacle (SplitStraddlingUnits, the graph
/// method split) and maps every state to its nearest unit again.
UnitGraph BuildUnitGraphOf(const ContinuousSampleSet& samples, const DiscretizationOptions& options,
                           bool split = false);

/// p distinct units drawn uniformly (the paper's "kernels randomly on the graph").
/// \throws InvalidArgument when p is outside [1, units].
std::vector<int> RandomUnits(int units, int p, Rng& rng);

/// What learning produced, with everything a report must show about its numerics.
struct ContinuousLearning {
  std::shared_ptr<const ContinuousModel> model;
  Lspi::Summary lspi;
  /// Samples with a non-zero reward (0: LSPI can only learn Q = 0, reported, not hidden).
  std::int64_t rewarded_samples = 0;
  /// Share of (unit, center) pairs with no path on the unit graph (GGK; kernel value 0 there).
  double unreachable_fraction = 0.0;
  /// LSTD-Q's rank and condition estimate in the last iteration, and whether any solve fell
  /// back to the minimum-norm solution.
  int rank = 0;
  double condition_estimate = 0.0;
  bool fallback_used = false;
  double basis_ms = 0.0;
  double lspi_ms = 0.0;
  /// Q-hat at every sample's s (t x m), from the training features and the final weights.
  Eigen::MatrixXd sample_q;
  /// p and the stored entries of the t x p training features (t p when dense).
  int num_features = 0;
  std::int64_t feature_nonzeros = 0;
  /// Sparse bases: state functions 0 at every sampled state, weight 0 (flag unvisited-features).
  int unvisited_features = 0;
  /// Diagnostic flags and sentences (trial_diagnostics.h): ill-conditioned, rank-deficient,
  /// no-reward, graph-disconnected.
  std::vector<std::string> flags;
  std::vector<std::string> warnings;
};

/// Learns a model on `samples` with any basis (a user's own ContinuousBasis included): the
/// features at every s and s' (sparse when the basis is), ContinuousLspi with `lspi`, and the
/// numerics' flags; with `units` (kernel bases) also the graph's. The one learning step of the
/// continuous pipeline, which LearnContinuous calls.
ContinuousLearning LearnWithBasis(const ContinuousSampleSet& samples,
                                  std::shared_ptr<const ContinuousBasis> basis,
                                  const Lspi::Options& lspi, int num_threads, double gamma,
                                  std::vector<std::string> action_names,
                                  std::vector<std::string> state_names,
                                  const Eigen::VectorXd& state_scale = Eigen::VectorXd(),
                                  const UnitGraph* units = nullptr);

/// Learns a model on `samples` with `method`, the units and graph of `units`, and `centers`
/// (a peer basis ignores both).
/// `action_names` (one per action) and `state_names` (one per component) go into the model, and
/// `state_scale` (empty: none) when `samples` and `units` are in scaled coordinates, so that the
/// model takes states in the domain's units. \throws InvalidArgument for sizes that disagree.
ContinuousLearning LearnContinuous(const ContinuousSampleSet& samples, const UnitGraph& units,
                                   const ContinuousMethodSpec& method,
                                   const std::vector<int>& centers, double gamma,
                                   std::vector<std::string> action_names,
                                   std::vector<std::string> state_names,
                                   const Eigen::VectorXd& state_scale = Eigen::VectorXd());

/// `samples` with every state and next state divided by `scale`, component by component.
/// \throws InvalidArgument unless scale has one positive finite number per component.
ContinuousSampleSet ScaleStates(const ContinuousSampleSet& samples, const Eigen::VectorXd& scale);

/// The samples-to-model pipeline's settings besides the method (`ggk lspi --continuous-samples`,
/// Python's ggk.lspi_continuous).
struct ContinuousPipelineOptions {
  /// DiscretizationFromString: "som", "som:ROWSxCOLUMNS" or "kmeans:K".
  std::string discretize = "som";
  /// Split the units that straddle a thin obstacle (the graph method split).
  bool split_units = false;
  /// Seeds k-means and the centers (Rng::ForStream(seed, 0, kCenters)).
  std::uint64_t seed = 1;
  double gamma = 0.9;
  /// One name per action and per state component; empty: a0, a1, ... and s0, s1, ...
  std::vector<std::string> action_names;
  std::vector<std::string> state_names;
  /// Each state component is divided by its scale before the pipeline (units, kernels, sigma
  /// and the model work on s / scale); empty: none. DefaultStateScale gives a domain's.
  Eigen::VectorXd state_scale;
};

/// A reference V* at fixed states (GridReference::Value on StateSpaceDomain::EvaluationStates), for
/// the MSE of a learned V-hat.
struct ReferenceValues {
  /// n x d, in the domain's units.
  ContinuousKernelBasis::PointMatrix states;
  Eigen::VectorXd values;
};
/// `reference` at the domain's first `count` evaluation states.
ReferenceValues ReferenceValuesOf(const GridReference& reference, const StateSpaceDomain& domain,
                                  int count);
/// mean over the states of (max_a Q-hat(s, a) - V*(s))^2, and the largest |error| in `max_error`
/// when it is not null.
double ReferenceMse(const ContinuousModel& model, const ReferenceValues& reference, int threads,
                    double* max_error = nullptr);

/// The range of a sample set's states and next states (the peer bases' box without a domain).
StateBox SampleBox(const ContinuousSampleSet& samples);
/// A StateSpaceDomain's box divided by `scale` (empty: none), the box peer bases scale into;
/// nullopt for other domains (the Khepera's sensors: the samples' range is used).
std::optional<StateBox> DomainBox(const ContinuousDomain& domain, const Eigen::VectorXd& scale);

/// The scale a continuous domain's states are learned in: a StateSpaceDomain's box extent
/// (upper - lower, so sigma is a fraction of the box), nothing (empty) for other domains, whose
/// components share one unit (the Khepera's sensors).
Eigen::VectorXd DefaultStateScale(const ContinuousDomain& domain);

/// The units and graph, the centers and the learned model (a peer basis: no units, no centers).
struct ContinuousPipelineResult {
  UnitGraph units;
  std::vector<int> centers;
  ContinuousLearning learning;
};

/// The memory LearnContinuousFromSamples needs beside the samples: the features at s and s_next
/// (t p each), the units' distances to the centers, the unit graph and LSTD-Q's dense system
/// (LstdQ::Memory, k = m p). LearnContinuousFromSamples checks it before it discretizes.
MemoryEstimate ContinuousPipelineMemory(const ContinuousSampleSet& samples,
                                        const ContinuousMethodSpec& method,
                                        const DiscretizationOptions& discretization);

/// BuildUnitGraphOf (with method.num_threads), `method.kernels` RandomUnits from
/// Rng::ForStream(seed, 0, kCenters), then LearnContinuous.
/// \throws InvalidArgument for a bad discretisation, p outside [1, units] or names of the wrong
///   count.
ContinuousPipelineResult LearnContinuousFromSamples(const ContinuousSampleSet& samples,
                                                    const ContinuousMethodSpec& method,
                                                    const ContinuousPipelineOptions& options);

/// The reference of a continuous config with reference_resolution: a GridReference of that
/// resolution with the config's gamma on `threads` threads, at the domain's first
/// ExperimentConfig::kReferenceStates evaluation states; nullopt without reference_resolution.
/// \throws InvalidArgument when the domain has no box; NumericalError when the grid does not
///   converge.
std::optional<ReferenceValues> ConfigReference(const ExperimentConfig& config,
                                               const ContinuousDomain& domain, int threads);

/// A continuous config's protocol with a basis of the caller's (a user's own, from C++ or Python:
/// docs/bases-comparison.md), so that its rows join the config's trials.csv and ggk compare pairs
/// them with the config's methods: for each trial (quick_trials with `quick`) and budget, the
/// same samples as RunContinuousTrial (Rng::ForStream(seed, trial, kSampling)) in the domain's
/// own units, `make(samples)` builds the basis, LearnWithBasis learns with the config's gamma,
/// the same test (kTest) and, with reference_resolution, the same MSE. Rows have method `name`,
/// basis the basis' name, kernels its p, sigma 0.
/// \throws InvalidArgument for a finite-domain config or an empty name.
std::vector<TrialRecord> RunBasisTrials(
    const ExperimentConfig& config, const std::string& name,
    const std::function<std::shared_ptr<const ContinuousBasis>(const ContinuousSampleSet&)>& make,
    bool quick, const Lspi::Options& lspi = Lspi::Options());

/// One trial of a continuous experiment config (ExperimentConfig::continuous): random walks in
/// `domain` from Rng::ForStream(seed, trial, kSampling), the unit graph of config.discretize
/// (k-means seeding from kDiscretization), and for every method, width and number of kernels:
/// centers from kCenters (the same units for every method at one p), LearnContinuous, and the
/// test of `test_domain` with noise from kTest (the same noise for every method). Rows have goal
/// "none", test_score set and the exact-solution metrics NaN. For trial 0 and a non-empty
/// out_folder it writes, as the config asks, states/units.csv (unit, row, column, the state
/// columns), states/graph.csv (i, j, w) and states/<label>.csv (each run's greedy action and Q-hat
/// at the units), and trajectories/<label>.csv (each run's roll-out from the test start, noise
/// from kRollout); label = METHOD_sSIGMA_pKERNELS.
/// States are learned in DefaultStateScale(domain); with `reference` each run's mse is
/// ReferenceMse against it.
std::vector<TrialRecord> RunContinuousTrial(const ExperimentConfig& config,
                                            const ContinuousDomain& domain,
                                            const ContinuousDomain& test_domain, int trial,
                                            const std::string& out_folder,
                                            const ReferenceValues* reference = nullptr);

}  // namespace ggk
