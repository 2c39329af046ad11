#pragma once
/// \file
/// The one greedy rule of ggk: exact solvers, LSPI and the width tuner's oracle objective all
/// choose actions with GreedyAction.

#include <limits>

#include "ggk/core/types.h"

namespace ggk {

/// Default tolerance under which two Q values count as tied.
inline constexpr double kDefaultTieTolerance = 1e-9;

/// The greedy action of one state over `m` actions: the lowest-index allowed action whose Q is
/// within `tie_tolerance` of the best allowed Q; kNoAction when no action is allowed.
/// `allowed(a)` says whether a is allowed, `q(a)` gives Q(s, a) (called for allowed a only).
/// Why a tolerance: exact comparisons would let 1e-16 rounding decide between truly tied actions.
template <typename Allowed, typename Value>
ActionId GreedyAction(int m, const Allowed& allowed, const Value& q,
                      double tie_tolerance = kDefaultTieTolerance) {
  double best = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (ActionId a = 0; a < m; ++a) {
    if (!allowed(a)) continue;
    const double value = q(a);
    if (!any || value > best) best = value;
    any = true;
  }
  if (!any) return kNoAction;
  for (ActionId a = 0; a < m; ++a) {
    if (allowed(a) && q(a) >= best - tie_tolerance) return a;
  }
  return kNoAction;  // only when a Q value is NaN
}

}  // namespace ggk
