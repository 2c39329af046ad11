#pragma once
/// \file
/// Where learned policies go wrong, state by state and over trials: each run's states that are
/// not optimal (trials/errors_NNNN.csv, one row per run), counted over the trials into
/// policy_errors.csv (a frequency map per method; the config key `policy_errors`).

#include <map>
#include <string>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/validation/policy_metrics.h"

namespace ggk {

/// One run's policy errors: PolicyMetrics::not_optimal and not_locally_optimal with the labels
/// of the run's trials.csv row.
struct PolicyErrorRecord {
  int trial = 0;
  std::string goal;
  std::string method;
  double sigma = 0.0;
  int kernels = 0;
  /// Ascending, distinct state ids.
  std::vector<StateId> not_optimal;
  std::vector<StateId> not_locally_optimal;

  static PolicyErrorRecord Of(int trial, std::string goal, std::string method, double sigma,
                              int kernels, const PolicyMetrics& metrics);
  bool operator==(const PolicyErrorRecord&) const = default;
};

/// The header of a trial's errors file: trial,goal,method,sigma,kernels,not_optimal,
/// not_locally_optimal (the two lists as space-separated state ids).
std::string PolicyErrorHeader();
/// One line (with newline) of a trial's errors file.
std::string FormatPolicyErrorRecord(const PolicyErrorRecord& record);

/// The records of a trial's errors file. \throws ParseError with file:line:column for a bad
/// header or row, a state id outside [0, num_states), or a list that is not ascending and
/// distinct.
std::vector<PolicyErrorRecord> ReadPolicyErrorFile(const std::string& path, int num_states);

/// Writes, atomically, policy_errors.csv: for every run label (goal, method, sigma, kernels, in
/// the order of first appearance) one row per non-goal state of that goal's domain:
/// goal,method,sigma,kernels,state,<coordinates>,trials,not_optimal,not_locally_optimal, the
/// last two counting the trials whose policy is not optimal in that state. `domains` maps a goal
/// convention's name to its domain. \throws InvalidArgument for a goal without a domain or a
/// state out of range; IoError.
void WritePolicyErrorMap(const std::string& path, const std::vector<PolicyErrorRecord>& records,
                         const std::map<std::string, const Domain*>& domains);

}  // namespace ggk
