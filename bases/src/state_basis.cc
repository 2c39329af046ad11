#include "ggk/bases/state_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(BasisType type) { return EnumToString(kBasisTypeNames, type); }

BasisType BasisTypeFromString(std::string_view text) {
  return EnumFromString(kBasisTypeNames, text, "basis");
}

const Eigen::MatrixXd& StateBasis::values() const {
  GGK_CHECK(!sparse_);
  return values_;
}

const SparseBasisValues& StateBasis::sparse_values() const {
  GGK_CHECK(sparse_);
  return sparse_values_;
}

void StateBasis::SetSparseValues(SparseBasisValues values) {
  values.makeCompressed();
  sparse_values_ = std::move(values);
  values_.resize(0, 0);
  sparse_ = true;
}

double StateBasis::Value(StateId s, int j) const {
  return sparse_ ? sparse_values_.coeff(s, j) : values_(s, j);
}

Eigen::VectorXd StateBasis::Row(StateId s) const {
  if (!sparse_) return values_.row(s).transpose();
  Eigen::VectorXd row = Eigen::VectorXd::Zero(num_features());
  for (SparseBasisValues::InnerIterator it(sparse_values_, s); it; ++it) row[it.col()] = it.value();
  return row;
}

Eigen::MatrixXd StateBasis::DenseValues() const {
  return sparse_ ? Eigen::MatrixXd(sparse_values_) : values_;
}

std::int64_t StateBasis::num_nonzeros() const {
  return sparse_ ? static_cast<std::int64_t>(sparse_values_.nonZeros())
                 : static_cast<std::int64_t>(values_.size());
}

}  // namespace ggk
