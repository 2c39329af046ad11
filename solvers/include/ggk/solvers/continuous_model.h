#pragma once
/// \file
/// A learned continuous-state policy that leaves ggk: everything needed to compute Q-hat and the
/// greedy action of any state vector, in one JSON file (docs/khepera.md, "Models"). Written by
/// `ggk lspi --model-out`, read by `ggk policy`.

#include <Eigen/Core>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ggk/bases/continuous_kernel_basis.h"
#include "ggk/bases/state_action_basis.h"
#include "ggk/graph/discretization.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// The JSON file (one object; numbers in the shortest form that reads back to the same double):
/// - "format": "ggk-continuous-model", "version": 1;
/// - "dimension": d; "state_names": d names; "actions": m action names;
/// - "discretization": {"method", "rows", "columns", "quantization_error", "topographic_error"
///   (null for k-means)};
/// - "units": k lists of d numbers; "edges": [i, j, w] triples of the unit graph (i < j);
/// - "basis": "ggk" or "ogk"; "extension": "copy"; "sigma"; "centers": p unit ids;
/// - "weights": m lists of p numbers, weights[a][j] = w[a + j m] (one list per action block, in
///   feature order);
/// - "distances" (ggk only): p lists of k numbers, the shortest-path distance from every unit to
///   center j (null where unreachable);
/// - "gamma";
/// - "state_scale" (optional, d positive numbers, 1 when absent): the model works on s / scale,
///   component by component, so units, distances and sigma are in those scaled coordinates.
/// Q-hat(s, a) = sum_j weights[a][j] K_j(s / scale), K_j the kernel of ContinuousKernelBasis.
///
/// A model of a peer basis (Fourier, tile coding, polynomial, RBF grid: peer_basis_spec.h) has
/// no units, edges, discretization, sigma, centers or distances; instead
/// - "basis": the family's name, "spec": its PeerBasisSpec (every parameter), "low" and "high":
///   d numbers each, the box it scales s / scale into;
/// and Q-hat(s, a) = sum_j weights[a][j] f_j(s / scale) for that family's functions f_j.
/// A user's own ContinuousBasis has no file form (WriteFile refuses it).
class ContinuousModel {
 public:
  /// `edges` and `discretization` describe a kernel basis' units (empty for other bases).
  ContinuousModel(std::shared_ptr<const ContinuousBasis> basis, Eigen::VectorXd weights,
                  std::vector<std::string> action_names, std::vector<std::string> state_names,
                  std::vector<Arc> edges, Discretization discretization, double gamma,
                  Eigen::VectorXd state_scale = Eigen::VectorXd());

  /// \throws ParseError with file:line:column and the field for every rule the file breaks
  ///   (unknown or missing keys, sizes that disagree, ids out of range, non-finite numbers).
  static ContinuousModel FromFile(const std::string& path);
  /// Writes the file atomically (temporary file, fsync, rename).
  /// \throws InvalidArgument for a basis without a file form (a user's own).
  void WriteFile(const std::string& path) const;

  const ContinuousBasis& basis() const { return *basis_; }
  const std::shared_ptr<const ContinuousBasis>& basis_ptr() const { return basis_; }
  /// The kernel basis (ggk, ogk), or nullptr for another family.
  const ContinuousKernelBasis* kernel_basis() const {
    return dynamic_cast<const ContinuousKernelBasis*>(basis_.get());
  }
  const Eigen::VectorXd& weights() const { return weights_; }
  int num_actions() const { return static_cast<int>(action_names_.size()); }
  const std::vector<std::string>& action_names() const { return action_names_; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<Arc>& edges() const { return edges_; }
  const Discretization& discretization() const { return discretization_; }
  double gamma() const { return gamma_; }
  /// The divisor of each state component before the kernels (all 1 when none was given).
  const Eigen::VectorXd& state_scale() const { return state_scale_; }

  /// Q-hat for every row of `states` (t x d, in the domain's own units): t x m. Parallel with
  /// num_threads.
  Eigen::MatrixXd QValues(const ContinuousKernelBasis::PointMatrix& states,
                          int num_threads = 1) const;

 private:
  std::shared_ptr<const ContinuousBasis> basis_;
  Eigen::VectorXd weights_;
  std::vector<std::string> action_names_;
  std::vector<std::string> state_names_;
  std::vector<Arc> edges_;
  Discretization discretization_;
  double gamma_;
  Eigen::VectorXd state_scale_;
};

/// The table `ggk policy` writes: header `row,action,q_<name>...`, then for each row of q (t x m)
/// its index, the greedy action's name (ContinuousLspi::Greedy) and every Q-hat value in the
/// shortest form that reads back to the same double.
void WriteGreedyTable(std::ostream& out, const std::vector<std::string>& action_names,
                      const Eigen::MatrixXd& q);

}  // namespace ggk
