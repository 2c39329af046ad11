#pragma once
// A dense copy of any state basis: the oracle of the sparse paths, which must give what the
// long-standing dense ones give on the same values.

#include "ggk/bases/state_basis.h"

namespace ggk::testing {

class DenseCopyBasis final : public StateBasis {
 public:
  explicit DenseCopyBasis(const StateBasis& basis) : type_(basis.type()) {
    values_ = basis.DenseValues();
    centers_ = basis.centers();
  }
  BasisType type() const override { return type_; }

 private:
  BasisType type_;
};

}  // namespace ggk::testing
