#pragma once
/// \file
/// Running an experiment: the scheduler that runs (or resumes) a config's trials in parallel and
/// writes config.json, trials/trial_NNNN.csv, trials.csv and summary.csv (docs/experiments.md).
/// The config is experiment_config.h, the rows trial_table.h, the aggregation
/// experiment_summary.h.

#include <functional>
#include <string>
#include <vector>

#include "ggk/validation/experiment_config.h"
#include "ggk/validation/experiment_summary.h"
#include "ggk/validation/trial_queue.h"
#include "ggk/validation/trial_table.h"

namespace ggk {

/// What the scheduler reports while it runs.
struct ExperimentEvent {
  enum class Kind {
    /// A trial ran and its file was written.
    kTrialFinished,
    /// A trial's complete file from an earlier run was kept.
    kTrialKept,
    /// A trial's file was incomplete or malformed (`message` says how); the trial runs again.
    kTrialIncomplete,
    /// Temporary files of killed runs were removed (`count` of them).
    kStaleFilesRemoved,
  };
  Kind kind = Kind::kTrialFinished;
  int trial = 0;
  /// Trials finished or kept so far, and the run's total.
  int done = 0;
  int total = 0;
  int count = 0;
  double seconds = 0.0;
  std::string message;
};

struct ExperimentOptions {
  /// Output folder (created): config.json, trials/trial_NNNN.csv, trials.csv, summary.csv.
  std::string out_folder;
  /// Parallel trials, 1 to kMaxJobs; results are identical for every value.
  int jobs = 1;
  /// Run quick_trials instead of trials.
  bool quick = false;
  /// Called for every event, one call at a time (from the worker threads); may be empty.
  std::function<void(const ExperimentEvent&)> progress;
  /// Where the trials come from (trial_queue.h); empty: this process runs them all. With a queue
  /// that spreads them over processes, every process calls RunExperiment with the same config
  /// and folder.
  TrialQueue* queue = nullptr;

  static constexpr int kMaxJobs = 1024;
};

/// Runs (or resumes) the experiment, or this process's share of it (ExperimentOptions::queue).
/// Trial t draws its samples from Rng::ForStream(seed, t, kSampling) and its centers from
/// Rng::ForStream(seed, t, kCenters), so finished trials kept in out_folder are reused when the
/// same config runs again there; a trial file that is empty, truncated or malformed is run again.
/// Nothing is written before the config has been checked against its domain (maze loads, p and
/// explicit centers fit its states). Returns the summary in the process that writes the tables, and
/// nothing in the others. \throws InvalidArgument when out_folder holds results of a different
/// config, or the config
///   does not fit its domain; ParseError for a bad maze.
std::vector<SummaryRow> RunExperiment(const ExperimentConfig& config,
                                      const ExperimentOptions& options);

}  // namespace ggk
