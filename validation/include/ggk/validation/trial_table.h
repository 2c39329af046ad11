#pragma once
/// \file
/// The rows of trials.csv as typed records with named columns: one table of columns that the
/// writer, the reader and the summary share, so no code indexes a CSV field by its position.

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/validation/trial.h"

namespace ggk {

/// One run of one method at one (sigma, p) in one trial under one goal convention.
struct TrialRecord {
  int trial = 0;
  std::string goal;
  std::string method;
  std::string basis;
  std::string extension;
  /// The swept width (0 for bases without one).
  double sigma = 0.0;
  int kernels = 0;
  /// k = m p state-action features.
  int features = 0;
  /// The random walks (episodes) the run learned from: the config's walks, or one of its
  /// learning-curve budgets (ExperimentConfig::budgets).
  int walks = 0;
  /// Against the exact solution; NaN, written empty, for continuous domains.
  double mse = 0.0;
  double fraction_optimal = 0.0;
  double fraction_locally_optimal = 0.0;
  /// The domain's policy test (PolicyMetrics::success_rate); NaN, written as an empty field,
  /// for domains without one (mazes).
  double success_rate = std::numeric_limits<double>::quiet_NaN();
  /// A continuous domain's test (ContinuousTestResult::score, the Khepera's forward moves before
  /// a collision, averaged over the test's repetitions); NaN, written empty, elsewhere.
  double test_score = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  /// ToString(Lspi::Termination).
  std::string termination;
  /// Rank of LSTD-Q's A in the last iteration.
  int rank = 0;
  /// Any LSTD-Q solve of the run fell back to the minimum-norm solution.
  bool fallback = false;
  /// LSTD-Q's condition estimate in the last iteration; NaN, written empty, when not computed.
  double condition = std::numeric_limits<double>::quiet_NaN();
  /// The run's diagnostic flags (trial_diagnostics.h), joined by ';'; empty when all is well.
  std::string flags;
  double graph_ms = 0.0;
  double basis_ms = 0.0;
  double lspi_ms = 0.0;
  double total_ms = 0.0;
  /// Tuned methods: the median tuned width and the tuning time; 0 otherwise.
  double tuned_sigma = 0.0;
  double tune_ms = 0.0;
  /// Distinct goal states the trial's samples enter (TrialResult::goals_entered).
  int goals_entered = 0;

  /// The record of `result` with the run's labels.
  static TrialRecord Of(int trial, std::string goal, const MethodSpec& method, double sigma,
                        int kernels, const TrialResult& result);
};

/// A column of trials.csv.
struct TrialColumn {
  std::string_view name;
  /// Wall-clock times, which differ between runs of the same config (everything else is
  /// determined by the config and the seed).
  bool timing = false;
};

/// The columns, in file order.
const std::vector<TrialColumn>& TrialColumns();
/// The header line of trials.csv (no newline).
std::string TrialHeader();
/// One CSV line (with newline); numbers in shortest round-trip form.
std::string FormatTrialRecord(const TrialRecord& record);

/// The records of a trials file (header line, then rows).
/// \throws ParseError with file:line:column when the header or a row is malformed.
std::vector<TrialRecord> ReadTrialFile(const std::string& path);

/// A trial file as the runner wrote it, or nullopt with `reason` set when it is missing, empty,
/// truncated or malformed, or does not hold exactly `expected_rows` rows of trial `trial` (such a
/// trial is run again).
std::optional<std::vector<TrialRecord>> ReadCompleteTrialFile(const std::string& path, int trial,
                                                              int expected_rows,
                                                              std::string* reason);

}  // namespace ggk
