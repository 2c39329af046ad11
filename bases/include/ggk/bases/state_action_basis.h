#pragma once
/// \file
/// Extending a state basis over actions: the copy (Eq. 14) and shift (Eq. 17) schemes.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ggk/bases/state_basis.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/estimated_model.h"

namespace ggk {

/// kCopy (Eq. 14): phi(s, a) block of a = f(s). kShift (Eq. 17): block of a =
/// sum_s' P-hat(s'|s, a) f(s'), with P-hat estimated from the samples; a pair never sampled falls
/// back to the copy block f(s).
enum class ActionExtension { kCopy, kShift };
/// The names of ActionExtension, in the order the command line and configs list them.
inline constexpr std::array<EnumName<ActionExtension>, 2> kActionExtensionNames = {{
    {ActionExtension::kCopy, "copy"},
    {ActionExtension::kShift, "shift"},
}};
std::string ToString(ActionExtension extension);
/// "copy" or "shift".
ActionExtension ActionExtensionFromString(std::string_view text);
/// The extension a family uses unless told otherwise: shift for GGK (the paper's GGK runs use
/// Eq. 17), copy for every other family (OGK, GLE, DW and tabular use Eq. 14 in the paper).
ActionExtension DefaultExtension(BasisType type);

/// Feature rows in block form: row i is zero except in the block of actions[i], which holds the
/// p values of row i of the blocks. actions[i] == kNoAction marks a zero row (an absorbing
/// sample's next state). The blocks are dense (`blocks`, t x p) unless `sparse`, when they are
/// row-major sparse (`sparse_blocks`, t x p) and `blocks` is empty: a sparse StateActionBasis
/// assembles sparse rows. This is the structure LSTD-Q exploits; ToSparse/ToDense give the
/// t x (m p) matrix with the paper's layout, feature index a + j m (Eq. 14 with 0-based a and j).
struct BlockFeatures {
  Eigen::MatrixXd blocks;
  SparseBasisValues sparse_blocks;
  bool sparse = false;
  std::vector<ActionId> actions;
  int num_actions = 0;

  /// t.
  Eigen::Index num_rows() const { return sparse ? sparse_blocks.rows() : blocks.rows(); }
  /// p.
  int num_state_features() const {
    return static_cast<int>(sparse ? sparse_blocks.cols() : blocks.cols());
  }
  /// k = m p.
  int num_features() const { return num_actions * num_state_features(); }
  Eigen::SparseMatrix<double, Eigen::RowMajor> ToSparse() const;
  Eigen::MatrixXd ToDense() const;
};

/// phi(s, a) for all (s, a), k = m p features with index a + j m. Built once: the copy blocks are
/// the state basis' rows, the shift blocks are computed for every sampled pair at construction.
/// Immutable; safe to share between threads.
class StateActionBasis {
 public:
  /// \param model required for kShift (P-hat), ignored for kCopy.
  /// \throws InvalidArgument when kShift has no model or the model's sizes differ.
  StateActionBasis(std::shared_ptr<const StateBasis> basis, int num_actions,
                   ActionExtension extension, const EstimatedModel* model = nullptr);

  int num_actions() const { return num_actions_; }
  int num_state_features() const { return num_state_features_; }
  /// k = m p.
  int num_features() const { return num_actions_ * num_state_features(); }
  ActionExtension extension() const { return extension_; }
  const StateBasis& state_basis() const { return *basis_; }
  /// Index of feature (action a, state feature j): a + j m.
  int FeatureIndex(ActionId a, int j) const { return a + j * num_actions_; }

  /// Whether the blocks are stored sparse (the state basis is sparse); Assemble then returns
  /// sparse rows.
  bool is_sparse() const { return basis_->is_sparse(); }
  /// The p values in the block of a of phi(s, a).
  Eigen::VectorXd Block(StateId s, ActionId a) const;
  /// The block of a of phi(s, a) times the p weights of that block (Q-hat(s, a) when they are
  /// the block's LSTD-Q weights), in either layout without forming the block.
  double BlockDot(StateId s, ActionId a, const Eigen::VectorXd& block_weights) const;
  /// The full k-vector phi(s, a).
  Eigen::VectorXd Features(StateId s, ActionId a) const;
  /// Rows phi(states[i], actions[i]) in block form; kNoAction gives a zero row.
  BlockFeatures Assemble(std::span<const StateId> states, std::span<const ActionId> actions) const;

 private:
  const double* BlockData(StateId s, ActionId a) const;
  // Sparse layout: the matrix and row that hold the block of (s, a).
  std::pair<const SparseBasisValues*, Eigen::Index> SparseBlock(StateId s, ActionId a) const;

  std::shared_ptr<const StateBasis> basis_;
  int num_actions_;
  int num_state_features_;
  ActionExtension extension_;
  // Dense layout.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_;  // n x p
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
      shifted_;  // sampled pairs x p
  // Sparse layout: the state basis' own sparse_values() are the copy blocks.
  SparseBasisValues sparse_shifted_;       // sampled pairs x p
  std::vector<std::int32_t> shifted_row_;  // s * m + a -> row of shifted_, or -1
};

}  // namespace ggk
