#pragma once
/// \file
/// Transition samples with real-vector states {s, a, r, s', terminal}: the input of the
/// continuous pipeline (SOM graph, continuous GGK, LSPI; docs/khepera.md), from any simulator.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ggk/core/types.h"

namespace ggk {

/// Samples of a continuous-state environment: row i is (s_i, a_i, r_i, s'_i, terminal_i) with
/// s_i, s'_i in R^d. States are stored as t x d row-major matrices.
///
/// CSV format: the header `s0,...,s{d-1},a,r,t0,...,t{d-1},terminal` in this order (t = the
/// next state), d read from it (1 to kMaxDimension); then one sample per line: finite numbers
/// (state components at most kMaxCoordinate in magnitude), `a` an integer action index from 0,
/// `terminal` 0 or 1. The number of actions is the largest index + 1 unless the reader is told
/// more. Numbers are written in the shortest form that reads back to the same double, so a
/// write-read round trip is exact.
class ContinuousSampleSet {
 public:
  using StateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  static constexpr int kMaxDimension = 1024;
  static constexpr int kMaxActions = 1024;
  /// The largest magnitude of a state component ggk accepts anywhere (sample files, state files,
  /// Python arrays, discretisation): squared distances between two states of up to kMaxDimension
  /// components then stay finite (1024 (2e100)^2 is about 4e203), so no SOM, k-means, nearest-unit
  /// or kernel computation forms inf. Scale larger coordinates before handing them to ggk.
  static constexpr double kMaxCoordinate = 1e100;
  /// The rule kMaxCoordinate states, as error messages print it.
  static constexpr const char* kCoordinateRule =
      "|x| <= 1e100, the bound that keeps squared distances between states finite";

  /// An empty set of d-dimensional samples over `num_actions` actions.
  /// \throws InvalidArgument unless 1 <= dimension <= kMaxDimension and 1 <= num_actions <=
  ///   kMaxActions.
  ContinuousSampleSet(int dimension, int num_actions);

  int dimension() const { return dimension_; }
  int num_actions() const { return num_actions_; }
  std::size_t size() const { return actions_.size(); }
  bool empty() const { return actions_.empty(); }

  /// Appends one sample. \throws InvalidArgument for a state component above kMaxCoordinate in
  /// magnitude, a wrong state size, an action outside
  /// [0, num_actions) or a non-finite number, naming the sample index.
  void Add(const Eigen::Ref<const Eigen::VectorXd>& s, ActionId a, double r,
           const Eigen::Ref<const Eigen::VectorXd>& s_next, bool terminal);

  /// s_i (rows) and s'_i (rows), t x d.
  StateMatrix states() const { return Rows(states_); }
  StateMatrix next_states() const { return Rows(next_states_); }
  Eigen::Map<const Eigen::VectorXd> state(std::size_t i) const {
    return {states_.data() + i * dimension_, dimension_};
  }
  Eigen::Map<const Eigen::VectorXd> next_state(std::size_t i) const {
    return {next_states_.data() + i * dimension_, dimension_};
  }
  ActionId action(std::size_t i) const { return actions_[i]; }
  double reward(std::size_t i) const { return rewards_[i]; }
  bool terminal(std::size_t i) const { return terminal_[i] != 0; }
  const std::vector<ActionId>& actions() const { return actions_; }
  const std::vector<double>& rewards() const { return rewards_; }

  /// Reads a sample CSV file; the set has min_actions actions when given (> 0), else the largest
  /// index + 1.
  /// \throws ParseError naming file, line and column for: a missing or empty file, a header that
  ///   is not `s0..s{d-1},a,r,t0..t{d-1},terminal`, a wrong number of fields, a field that is not
  ///   a finite number, an action that is not an integer in [0, kMaxActions) (below min_actions
  ///   when given), a terminal flag other than 0/1, and a file without samples.
  static ContinuousSampleSet ReadCsv(const std::string& path, int min_actions = 0);
  /// Reads a CSV of states alone, header s0,...,s{d-1} (ggk policy --states), one row each,
  /// every component finite with |x| <= kMaxCoordinate.
  /// \throws ParseError naming file, line and column for: a missing or empty file, a header that
  ///   is not s0..s{d-1}, a wrong number of fields, a bad number, and a file without states.
  static StateMatrix ReadStatesCsv(const std::string& path, int dimension);
  /// Writes the CSV file atomically (temporary file, fsync, rename).
  void WriteCsv(const std::string& path) const;
  /// The header for dimension d.
  static std::string Header(int dimension);

  friend bool operator==(const ContinuousSampleSet&, const ContinuousSampleSet&) = default;

 private:
  StateMatrix Rows(const std::vector<double>& flat) const;

  int dimension_;
  int num_actions_;
  std::vector<double> states_;
  std::vector<double> next_states_;
  std::vector<ActionId> actions_;
  std::vector<double> rewards_;
  std::vector<std::uint8_t> terminal_;
};

}  // namespace ggk
