#pragma once
/// \file
/// LSPI on continuous-state samples (paper section 6.2): the features of each sample's s and s'
/// are computed once (a t x p matrix each, for example ContinuousKernelBasis::Features) and
/// copied over actions (Eq. 14); the loop, the LSTD-Q assembly and every solver back-end are
/// Lspi's.

#include <Eigen/Core>
#include <vector>

#include "ggk/core/continuous_sample_set.h"
#include "ggk/solvers/lspi.h"

namespace ggk {

class ContinuousLspi {
 public:
  struct Result {
    /// k = m p weights, index a + j m (Eq. 14 layout).
    Eigen::VectorXd weights;
    /// The greedy action at each sample's next state under the final weights (kNoAction after a
    /// terminal step).
    std::vector<ActionId> next_policy;
    /// Sparse features only: state functions that are 0 at every sampled state s (tiles no
    /// sample visits). LSPI runs on the basis without them and their weights are 0.
    int unvisited_features = 0;
  };

  explicit ContinuousLspi(const Lspi::Options& options);

  /// Runs LSPI. `features` and `next_features` are t x p: the state functions at s_i and s'_i.
  /// Every action is allowed in every state. The policy LSPI improves is the greedy action at
  /// each s'_i; it stops by Lspi's rules (weight change, a policy cycle, the iteration cap).
  /// \throws InvalidArgument when the sizes disagree or the set is empty.
  Result Run(const Eigen::MatrixXd& features, const Eigen::MatrixXd& next_features,
             const ContinuousSampleSet& samples, double gamma,
             Lspi::Summary* summary = nullptr) const;
  /// Run for sparse features (ContinuousBasis::SparseFeatures, tile coding): LSTD-Q's sparse
  /// path (LstdQ's kAuto picks a sparse back-end), the same loop and stopping rules. A state
  /// function that is 0 at every s_i (a tile no sample visits) has an empty row in LSTD-Q's A
  /// whatever the policy; LSPI then runs on the basis without those functions (their values at
  /// the s'_i dropped too) and gives them weight 0, the tile-coding convention for unvisited
  /// tiles, so that the system is not singular by construction (Result::unvisited_features).
  Result Run(const SparseBasisValues& features, const SparseBasisValues& next_features,
             const ContinuousSampleSet& samples, double gamma,
             Lspi::Summary* summary = nullptr) const;

  /// Q-hat(s_i, a) = sum_j w[a + j m] f_j(s_i) for the t x p features: t x m.
  static Eigen::MatrixXd QValues(const Eigen::MatrixXd& features, const Eigen::VectorXd& weights,
                                 int num_actions);
  static Eigen::MatrixXd QValues(const SparseBasisValues& features, const Eigen::VectorXd& weights,
                                 int num_actions);
  /// The greedy action of each row of q (ties: the lowest index within tie_tolerance).
  static std::vector<ActionId> Greedy(const Eigen::MatrixXd& q,
                                      double tie_tolerance = kDefaultTieTolerance);

 private:
  template <typename Features>
  Result RunWith(const Features& features, const Features& next_features,
                 const ContinuousSampleSet& samples, double gamma, Lspi::Summary* summary) const;

  Lspi::Options options_;
};

}  // namespace ggk
