#pragma once
/// \file
/// Experiment configs: one typed schema (a table of keys with type, rule, default, meaning and the
/// result column each produces) that the parser, the canonical writer and the key tables of
/// docs/experiments.md (`ggk experiment --keys`) all read.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/goal_convention.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/khepera_domain.h"
#include "ggk/validation/trial.h"

namespace ggk {

/// One method of a config with the values its sweep takes.
struct MethodSweep {
  MethodSpec method;
  /// Widths to sweep (kernel bases), distinct; a single unused 0 for GLE, DW and tabular.
  std::vector<double> sigmas = {5.0};
  /// Numbers of state functions p to sweep, distinct.
  std::vector<int> kernels = {10};
  /// A method of a continuous-domain config (set by the parser; decides which keys apply).
  bool continuous = false;
};

/// A parsed, validated experiment config (docs/experiments.md lists every key).
///
/// Rules beyond each key's type and range: keys are known and given once per object; lists are
/// non-empty and hold distinct values (goals, sigma, kernels, method names), so no two runs of a
/// trial share a row of the summary; keys that apply only to some methods (sigma to kernel
/// bases, tune_* to tuned methods, levels to DW...) are refused elsewhere; integers are exact.
struct ExperimentConfig {
  std::string name;
  std::string description;
  /// "maze:PATH" with PATH absolute: a relative path in the file is resolved against the config
  /// file's folder when it is read, so the canonical JSON loads back from anywhere.
  std::string domain;
  /// Continuous domains: where the learned policies are tested (a continuous spec, absolute like
  /// domain); empty means the domain itself (it needs a test start).
  std::string test_domain;
  /// Continuous domains: "som", "som:RxC" or "kmeans:K" (DiscretizationFromString).
  std::string discretize = "som";
  /// Continuous domains: the Khepera simulator's parameters for both arenas; the key
  /// `simulator` sets the reconstructed ones (KheperaOptions::ReadRecon), for sensitivity studies.
  KheperaOptions simulator;
  /// Finite domains only (a continuous domain has no goals; its rows say "none").
  std::vector<GoalConvention> goals = {GoalConvention::kAbsorbing};
  double gamma = 0.9;
  RandomWalkSampler::Options sampling;
  int trials = 100;
  int quick_trials = 5;
  std::uint64_t seed = 1;
  /// Write per-state V-hat and policies of trial 0 (for value and policy figures); for
  /// continuous domains, trial 0's units with each run's greedy action, and the unit graph.
  bool save_states = false;
  /// Finite domains: write each trial's non-optimal states (trials/errors_NNNN.csv) and their
  /// counts over all trials (policy_errors.csv, PolicyErrorRecord).
  bool policy_errors = false;
  /// Continuous domains: steps of a roll-out from the test start that trial 0 writes for every
  /// run (map building, paper Figure 19); 0 writes none.
  int trajectory_steps = 0;
  /// Continuous testbeds (StateSpaceDomain): the resolution of a grid reference V* (one count per
  /// state component) computed once per run with the config's gamma; every run's MSE of V-hat
  /// against it on the domain's first kReferenceStates evaluation states goes into the `mse`
  /// column. Empty: none (the column stays empty).
  std::vector<int> reference_resolution;
  static constexpr int kReferenceStates = 1000;
  /// Learning curves: numbers of walks (episodes) to learn from, distinct, each at most
  /// sampling.num_walks. Every run of a trial is repeated at each budget b on the first b of the
  /// trial's walks (RandomWalkSampler draws walk by walk from one stream, so the samples are
  /// nested), and the `walks` column says which. Empty: one budget, all the walks.
  std::vector<int> budgets;
  /// The budgets the runner uses: `budgets`, or {sampling.num_walks} when it is empty.
  std::vector<int> WalkBudgets() const;

  /// Whether the domain has continuous states (khepera:PATH, mountain-car, ...).
  bool continuous() const;
  std::vector<MethodSweep> methods;

  /// Runs of one trial: budgets x goals x sum over methods of |sigmas| x |kernels| (at most
  /// 100,000 in a
  /// parsed config; 64 bits so the parser can bound it before it trusts it).
  std::int64_t RunsPerTrial() const;

  /// \throws ParseError naming the file, the JSON path (`methods[2].kernels[0]`) and line:column.
  static ExperimentConfig FromFile(const std::string& path);
  /// Parses `text` as if read from `source`; relative maze paths are resolved against
  /// `base_folder`.
  static ExperimentConfig FromText(std::string_view text, const std::string& source,
                                   const std::string& base_folder);
  /// Every key that applies, in the schema's order, as JSON that FromText reads back to an equal
  /// config. `with_trial_counts` false leaves out trials and quick_trials (what resuming
  /// compares: a run may be extended with more trials in the same folder).
  std::string CanonicalJson(bool with_trial_counts = true) const;
};

/// The documentation view of one key of the schema.
struct ConfigKey {
  std::string_view key;
  /// "string", "integer", "number", "boolean", "list of ..." (a list key also takes one value).
  std::string_view type;
  /// The rule a value must follow (range, choices).
  std::string rule;
  /// Default, or "required".
  std::string_view default_value;
  /// The methods or settings it applies to ("" for all).
  std::string_view applies_to;
  /// Column of trials.csv it produces ("" if none).
  std::string_view column;
  std::string_view meaning;
};

/// Keys of the config object, then of each methods[] object, in the order the writer uses.
std::vector<ConfigKey> ExperimentConfigKeys();
std::vector<ConfigKey> MethodConfigKeys();

/// The two key tables as Markdown, as docs/experiments.md shows them (a test compares).
std::string ConfigKeysMarkdown();

}  // namespace ggk
