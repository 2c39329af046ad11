#pragma once
/// \file
/// Transition samples {s, a, r, s', absorbing} and their CSV file format.

#include <cstddef>
#include <string>
#include <vector>

#include "ggk/core/types.h"

namespace ggk {

class Domain;

/// One observed transition.
struct Sample {
  StateId s = 0;
  ActionId a = 0;
  double r = 0.0;
  StateId s_next = 0;
  /// The step ended the episode (entered an absorbing goal): no bootstrap from s_next.
  bool absorbing = false;

  friend bool operator==(const Sample&, const Sample&) = default;
};

/// An ordered collection of samples.
///
/// CSV format: a header row naming the columns `s,a,r,s_next,absorbing` (in any order, each exactly
/// once, no others), then one sample per line; states and actions are 0-based integers, r a finite
/// decimal number, absorbing 0 or 1. Fields are not quoted. Rewards are written in the shortest
/// form that reads back to the same double, so a write-read round trip is exact.
class SampleSet {
 public:
  SampleSet() = default;
  explicit SampleSet(std::vector<Sample> samples) : samples_(std::move(samples)) {}

  std::size_t size() const { return samples_.size(); }
  bool empty() const { return samples_.empty(); }
  const Sample& operator[](std::size_t i) const { return samples_[i]; }
  void push_back(const Sample& sample) { samples_.push_back(sample); }
  void reserve(std::size_t n) { samples_.reserve(n); }
  std::vector<Sample>::const_iterator begin() const { return samples_.begin(); }
  std::vector<Sample>::const_iterator end() const { return samples_.end(); }
  const std::vector<Sample>& samples() const { return samples_; }

  /// Reads a sample CSV file. When `domain` is given, every sample is also checked against it:
  /// states and actions in range and allowed, and (unless `check_transitions` is false, for
  /// samples of another model of the same state space) a transition the domain can make
  /// (Domain::CanProduce: the next state, the reward and the absorbing flag).
  /// \throws ParseError naming file, line and column for: a missing file (line 0), a wrong header,
  ///   a wrong number of fields, a non-numeric or non-finite field, an absorbing flag other than
  ///   0/1, (with a domain) a sample that breaks one of the rules above, and a file with the
  ///   header only (no command has a use for zero samples).
  static SampleSet ReadCsv(const std::string& path, const Domain* domain = nullptr,
                           bool check_transitions = true);

  /// Writes the CSV file atomically (temporary file, then rename).
  /// \throws IoError when the file cannot be written.
  void WriteCsv(const std::string& path) const;

  /// Checks every sample against `domain` (finite reward, states and actions in range and allowed;
  /// not the transition itself); throws InvalidArgument naming the sample index.
  void Validate(const Domain& domain) const;

  friend bool operator==(const SampleSet&, const SampleSet&) = default;

 private:
  std::vector<Sample> samples_;
};

}  // namespace ggk
