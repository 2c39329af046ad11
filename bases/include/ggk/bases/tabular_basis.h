#pragma once
/// \file
/// The tabular (indicator) basis: one function per state, the exact-representation baseline.

#include "ggk/bases/state_basis.h"

namespace ggk {

/// f_j(s) = 1 if s = j else 0 (p = n). With it LSTD-Q is model-based policy evaluation on the
/// estimated model, which makes it the oracle-friendly baseline of the approximate bases.
class TabularBasis final : public StateBasis {
 public:
  explicit TabularBasis(int num_states);
  BasisType type() const override { return BasisType::kTabular; }
};

}  // namespace ggk
