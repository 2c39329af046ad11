#pragma once
/// \file
/// A near-exact reference for a continuous task (issue 33): V* and the greedy policy of a
/// StateSpaceDomain by value iteration on a regular grid over its box, with V multilinearly
/// interpolated between grid nodes:
///   V(x) <- max_a sum_o w_o [ r_o + gamma (terminal_o ? 0 : V~(x'_o)) ]   at every node x,
/// the outcomes o and weights w_o from the domain's noise quadrature (Outcomes), V~ the
/// interpolation of the current values, terminal nodes held at 0. Jacobi sweeps (every node from
/// the previous sweep's values), so results do not depend on the thread count. A reference is
/// only as good as its grid: RefinementError compares two resolutions on the same states.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ggk/core/memory_estimate.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk {

class GridReference {
 public:
  struct Options {
    /// Nodes per state component, each from 2 to 65535 (a periodic component's nodes cover
    /// [lower, upper) evenly, another's [lower, upper] including both ends).
    std::vector<int> resolution;
    double gamma = 0.99;
    /// Sweeps stop when the largest change of a node's value is at most this.
    double tolerance = 1e-9;
    int max_sweeps = 100000;
    int num_threads = 1;
  };

  /// Runs value iteration. \throws InvalidArgument for a resolution that does not fit the domain,
  /// a gamma outside [0, 1) or a tolerance not positive; ResourceExhausted when Memory exceeds
  /// the budget.
  static GridReference Compute(const StateSpaceDomain& domain, const Options& options);
  /// The memory Compute needs: the values twice, and per node and action the outcomes' cells.
  static MemoryEstimate Memory(const StateSpaceDomain& domain, const std::vector<int>& resolution);

  /// V~(s): the interpolated node values (s clamped to the box, periodic components wrapped).
  /// Terminal nodes hold 0; a state in the terminal region is worth 0 by definition, which the
  /// caller knows from the domain (EvaluationStates skips them).
  double Value(const Eigen::VectorXd& s) const;
  /// Q(s, a) for every action: one step of the domain's quadrature, then V~.
  Eigen::VectorXd QValues(const StateSpaceDomain& domain, const Eigen::VectorXd& s) const;
  /// The greedy action of QValues (lowest index on ties).
  ActionId GreedyAction(const StateSpaceDomain& domain, const Eigen::VectorXd& s) const;

  const std::string& domain_name() const { return domain_name_; }
  const std::string& domain_settings() const { return settings_; }
  const std::vector<int>& resolution() const { return resolution_; }
  double gamma() const { return gamma_; }
  int sweeps() const { return sweeps_; }
  /// The largest change in the last sweep, and whether it reached the tolerance.
  double residual() const { return residual_; }
  bool converged() const { return converged_; }
  /// Wall time of Compute (0 for a reference read from a file).
  double compute_ms() const { return compute_ms_; }
  /// The node values, first component fastest.
  const Eigen::VectorXd& values() const { return values_; }
  /// The state of node `index` (the order of values()).
  Eigen::VectorXd NodeState(Eigen::Index index) const;

  /// Writes the reference as text (key,value lines, then one value per line, shortest round-trip
  /// form), atomically. ReadFile(path, domain) gives back the same reference.
  void WriteFile(const std::string& path) const;
  /// Reads a reference written by WriteFile for `domain`. \throws ParseError naming the file and
  /// line for a malformed file, or a file written for another domain, other settings or another
  /// box (it would be silently wrong).
  static GridReference ReadFile(const std::string& path, const StateSpaceDomain& domain);

 private:
  GridReference() = default;
  std::string domain_name_;
  std::string settings_;
  std::vector<int> resolution_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<bool> periodic_;
  double gamma_ = 0.0;
  int sweeps_ = 0;
  double residual_ = 0.0;
  bool converged_ = false;
  double compute_ms_ = 0.0;
  Eigen::VectorXd values_;
  std::vector<std::uint8_t> terminal_;
};

/// How far apart two references of the same domain are on `states`: the largest and the
/// root-mean-square difference of their values (the grid-refinement error of the coarser one).
struct RefinementError {
  double max_abs = 0.0;
  double rms = 0.0;
};
RefinementError CompareReferences(const GridReference& a, const GridReference& b,
                                  const std::vector<Eigen::VectorXd>& states);

}  // namespace ggk
