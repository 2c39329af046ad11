#include "ggk/bases/state_action_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(ActionExtension extension) {
  return EnumToString(kActionExtensionNames, extension);
}

ActionExtension ActionExtensionFromString(std::string_view text) {
  return EnumFromString(kActionExtensionNames, text, "action extension");
}

ActionExtension DefaultExtension(BasisType type) {
  return type == BasisType::kGeodesicGaussian ? ActionExtension::kShift : ActionExtension::kCopy;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> BlockFeatures::ToSparse() const {
  const auto t = static_cast<Eigen::Index>(blocks.rows());
  const auto p = static_cast<int>(blocks.cols());
  Eigen::SparseMatrix<double, Eigen::RowMajor> phi(t, num_features());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(t) * p);
  for (Eigen::Index i = 0; i < t; ++i) {
    if (actions[i] == kNoAction) continue;
    for (int j = 0; j < p; ++j) {
      if (blocks(i, j) != 0.0)
        entries.emplace_back(static_cast<int>(i), actions[i] + j * num_actions, blocks(i, j));
    }
  }
  phi.setFromTriplets(entries.begin(), entries.end());
  return phi;
}

Eigen::MatrixXd BlockFeatures::ToDense() const { return Eigen::MatrixXd(ToSparse()); }

StateActionBasis::StateActionBasis(std::shared_ptr<const StateBasis> basis, int num_actions,
                                   ActionExtension extension, const EstimatedModel* model)
    : basis_(std::move(basis)), num_actions_(num_actions), extension_(extension) {
  GGK_CHECK(basis_ != nullptr);
  if (num_actions < 1)
    throw InvalidArgument(
        fmt::format("StateActionBasis: num_actions = {} must be >= 1", num_actions));
  const int n = basis_->num_states();
  const int p = basis_->num_features();
  rows_ = basis_->values();
  shifted_row_.assign(static_cast<std::size_t>(n) * num_actions, -1);
  if (extension != ActionExtension::kShift) return;
  if (model == nullptr) {
    throw InvalidArgument(
        "StateActionBasis: the shift scheme (Eq. 17) needs the model estimated from samples");
  }
  if (model->num_states() != n || model->num_actions() != num_actions) {
    throw InvalidArgument(
        fmt::format("StateActionBasis: the model has {} states x {} actions, the basis {} x {}",
                    model->num_states(), model->num_actions(), n, num_actions));
  }
  shifted_.resize(static_cast<Eigen::Index>(model->num_sampled_pairs()), p);
  Eigen::Index row = 0;
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < num_actions; ++a) {
      if (!model->is_sampled(s, a)) continue;
      shifted_.row(row).setZero();
      for (const auto& next : model->successors(s, a))
        shifted_.row(row) += next.probability * rows_.row(next.next);
      shifted_row_[static_cast<std::size_t>(s) * num_actions + a] = static_cast<std::int32_t>(row);
      ++row;
    }
  }
}

const double* StateActionBasis::BlockData(StateId s, ActionId a) const {
  const std::int32_t row = shifted_row_[static_cast<std::size_t>(s) * num_actions_ + a];
  return row >= 0 ? shifted_.row(row).data() : rows_.row(s).data();
}

Eigen::VectorXd StateActionBasis::Block(StateId s, ActionId a) const {
  return Eigen::Map<const Eigen::VectorXd>(BlockData(s, a), num_state_features());
}

Eigen::VectorXd StateActionBasis::Features(StateId s, ActionId a) const {
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(num_features());
  const double* block = BlockData(s, a);
  for (int j = 0; j < num_state_features(); ++j) phi[FeatureIndex(a, j)] = block[j];
  return phi;
}

BlockFeatures StateActionBasis::Assemble(std::span<const StateId> states,
                                         std::span<const ActionId> actions) const {
  GGK_CHECK(states.size() == actions.size());
  const int p = num_state_features();
  BlockFeatures features;
  features.num_actions = num_actions_;
  features.actions.assign(actions.begin(), actions.end());
  features.blocks.resize(static_cast<Eigen::Index>(states.size()), p);
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (actions[i] == kNoAction) {
      features.blocks.row(static_cast<Eigen::Index>(i)).setZero();
      continue;
    }
    features.blocks.row(static_cast<Eigen::Index>(i)) =
        Eigen::Map<const Eigen::RowVectorXd>(BlockData(states[i], actions[i]), p);
  }
  return features;
}

}  // namespace ggk
