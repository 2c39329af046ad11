#include "ggk/bases/state_action_basis.h"

#include <fmt/format.h>

#include <algorithm>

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
  const Eigen::Index t = num_rows();
  const int p = num_state_features();
  Eigen::SparseMatrix<double, Eigen::RowMajor> phi(t, num_features());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(sparse ? static_cast<std::size_t>(sparse_blocks.nonZeros())
                         : static_cast<std::size_t>(t) * p);
  for (Eigen::Index i = 0; i < t; ++i) {
    if (actions[i] == kNoAction) continue;
    const auto row = static_cast<int>(i);
    if (sparse) {
      for (SparseBasisValues::InnerIterator it(sparse_blocks, i); it; ++it) {
        if (it.value() != 0.0)
          entries.emplace_back(row, actions[i] + static_cast<int>(it.col()) * num_actions,
                               it.value());
      }
      continue;
    }
    for (int j = 0; j < p; ++j) {
      if (blocks(i, j) != 0.0)
        entries.emplace_back(row, actions[i] + j * num_actions, blocks(i, j));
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
  num_state_features_ = p;
  if (!basis_->is_sparse()) rows_ = basis_->values();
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
  const auto pairs = static_cast<Eigen::Index>(model->num_sampled_pairs());
  if (basis_->is_sparse()) {
    // Each shifted row is the P-hat mixture of sparse rows: accumulated in a dense p-vector,
    // then written back in column order, so that the row keeps only the union of supports.
    const SparseBasisValues& f = basis_->sparse_values();
    sparse_shifted_.resize(pairs, p);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(p);
    std::vector<std::uint8_t> touched(static_cast<std::size_t>(p), 0);
    std::vector<Eigen::Index> columns;
    Eigen::Index row = 0;
    for (StateId s = 0; s < n; ++s) {
      for (ActionId a = 0; a < num_actions; ++a) {
        if (!model->is_sampled(s, a)) continue;
        columns.clear();
        for (const auto& next : model->successors(s, a)) {
          for (SparseBasisValues::InnerIterator it(f, next.next); it; ++it) {
            if (touched[static_cast<std::size_t>(it.col())] == 0) {
              touched[static_cast<std::size_t>(it.col())] = 1;
              columns.push_back(it.col());
            }
            sum[it.col()] += next.probability * it.value();
          }
        }
        std::sort(columns.begin(), columns.end());
        sparse_shifted_.startVec(row);
        for (Eigen::Index j : columns) {
          sparse_shifted_.insertBack(row, j) = sum[j];
          sum[j] = 0.0;
          touched[static_cast<std::size_t>(j)] = 0;
        }
        shifted_row_[static_cast<std::size_t>(s) * num_actions + a] =
            static_cast<std::int32_t>(row);
        ++row;
      }
    }
    sparse_shifted_.finalize();
    return;
  }
  shifted_.resize(pairs, p);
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

std::pair<const SparseBasisValues*, Eigen::Index> StateActionBasis::SparseBlock(StateId s,
                                                                                ActionId a) const {
  const std::int32_t row = shifted_row_[static_cast<std::size_t>(s) * num_actions_ + a];
  if (row >= 0) return {&sparse_shifted_, row};
  return {&basis_->sparse_values(), s};
}

Eigen::VectorXd StateActionBasis::Block(StateId s, ActionId a) const {
  if (!is_sparse()) return Eigen::Map<const Eigen::VectorXd>(BlockData(s, a), num_state_features());
  Eigen::VectorXd block = Eigen::VectorXd::Zero(num_state_features());
  const auto [matrix, row] = SparseBlock(s, a);
  for (SparseBasisValues::InnerIterator it(*matrix, row); it; ++it) block[it.col()] = it.value();
  return block;
}

double StateActionBasis::BlockDot(StateId s, ActionId a,
                                  const Eigen::VectorXd& block_weights) const {
  if (!is_sparse()) {
    return Eigen::Map<const Eigen::VectorXd>(BlockData(s, a), num_state_features())
        .dot(block_weights);
  }
  const auto [matrix, row] = SparseBlock(s, a);
  double sum = 0.0;
  for (SparseBasisValues::InnerIterator it(*matrix, row); it; ++it)
    sum += it.value() * block_weights[it.col()];
  return sum;
}

Eigen::VectorXd StateActionBasis::Features(StateId s, ActionId a) const {
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(num_features());
  const Eigen::VectorXd block = Block(s, a);
  for (int j = 0; j < num_state_features(); ++j) phi[FeatureIndex(a, j)] = block[j];
  return phi;
}

BlockFeatures StateActionBasis::Assemble(std::span<const StateId> states,
                                         std::span<const ActionId> actions) const {
  GGK_CHECK(states.size() == actions.size());
  const int p = num_state_features();
  const auto t = static_cast<Eigen::Index>(states.size());
  BlockFeatures features;
  features.num_actions = num_actions_;
  features.actions.assign(actions.begin(), actions.end());
  if (is_sparse()) {
    features.sparse = true;
    SparseBasisValues& out = features.sparse_blocks;
    out.resize(t, p);
    Eigen::Index nonzeros = 0;
    for (Eigen::Index i = 0; i < t; ++i) {
      if (actions[i] == kNoAction) continue;
      const auto [matrix, row] = SparseBlock(states[i], actions[i]);
      nonzeros += matrix->outerIndexPtr()[row + 1] - matrix->outerIndexPtr()[row];
    }
    out.reserve(nonzeros);
    for (Eigen::Index i = 0; i < t; ++i) {
      out.startVec(i);
      if (actions[i] == kNoAction) continue;
      const auto [matrix, row] = SparseBlock(states[i], actions[i]);
      for (SparseBasisValues::InnerIterator it(*matrix, row); it; ++it)
        out.insertBack(i, it.col()) = it.value();
    }
    out.finalize();
    return features;
  }
  features.blocks.resize(t, p);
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
