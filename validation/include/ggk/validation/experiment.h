#pragma once
/// \file
/// Experiments: a JSON config of domain, sampling protocol, methods and sweeps, run as trials with
/// one seed each, written as trials.csv and summary.csv (docs/experiments.md).

#include <cstdint>
#include <string>
#include <vector>

#include "ggk/core/goal_convention.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/validation/trial.h"

namespace ggk {

/// One method of a config with the values its sweep takes.
struct MethodSweep {
  MethodSpec method;
  /// Widths to sweep (kernel bases); a single unused 0 for GLE, DW and tabular.
  std::vector<double> sigmas;
  /// Numbers of state functions p to sweep.
  std::vector<int> kernels;
};

/// A parsed, validated experiment config.
///
/// JSON format (every key but name, domain and methods has a default):
///   {"name": "fig8-9-sutton", "domain": "maze:../mazes/sutton.txt", "goals": ["absorbing"],
///    "gamma": 0.9, "walks": 20, "length": 300, "trials": 100, "quick_trials": 5, "seed": 1,
///    "save_states": false,
///    "methods": [{"name": "GGK", "basis": "ggk", "extension": "shift",
///                 "centers": "goals-uniform", "sigma": [1, 5, 9], "kernels": [5, 10, 40],
///                 "solver": "dense-qr", "ridge": 0, "max_iterations": 20}, ...]}
/// A kernel method with "tune": "cv-td", "mspbe" or "oracle-mse" (and optionally "tune_per_kernel",
/// "tune_rounds") tunes its width in every trial, starting from its sigma (docs/tuning.md).
/// A relative maze path is relative to the config file's folder.
struct ExperimentConfig {
  std::string name;
  std::string domain;
  /// Folder that relative domain paths are resolved against.
  std::string base_folder;
  std::vector<GoalConvention> goals = {GoalConvention::kAbsorbing};
  double gamma = 0.9;
  RandomWalkSampler::Options sampling;
  int trials = 100;
  int quick_trials = 5;
  std::uint64_t seed = 1;
  /// Write per-state V-hat and policies of trial 0 (for value and policy figures).
  bool save_states = false;
  std::vector<MethodSweep> methods;

  /// \throws ParseError naming the file and the field (or byte offset for JSON syntax errors).
  static ExperimentConfig FromFile(const std::string& path);
  /// The config as canonical JSON without the trial counts (resuming compares it).
  std::string CanonicalJson() const;
};

struct ExperimentOptions {
  /// Output folder (created): config.json, trials/trial_NNNN.csv, trials.csv, summary.csv.
  std::string out_folder;
  /// Parallel trials, >= 1; results are identical for every value.
  int jobs = 1;
  /// Run quick_trials instead of trials.
  bool quick = false;
  /// Progress lines on stderr.
  bool progress = true;
};

/// One row of summary.csv.
struct SummaryRow {
  std::string goal;
  std::string method;
  double sigma = 0.0;
  int kernels = 0;
  int trials = 0;
  double mse_mean = 0, mse_std = 0, mse_se = 0;
  double optimal_mean = 0, optimal_std = 0, optimal_se = 0;
  double local_mean = 0;
  double total_ms_mean = 0, basis_ms_mean = 0, lspi_ms_mean = 0;
  /// Tuned methods: mean tuned width and tuning time.
  double tuned_sigma_mean = 0, tune_ms_mean = 0;
};

/// Runs (or resumes) the experiment. Trial t draws its samples from
/// Rng::ForStream(seed, t, kSampling) and its centers from Rng::ForStream(seed, t, kCenters), so
/// finished trials kept in out_folder are reused when the same config runs again there.
/// \throws InvalidArgument when out_folder holds results of a different config.
std::vector<SummaryRow> RunExperiment(const ExperimentConfig& config,
                                      const ExperimentOptions& options);

}  // namespace ggk
