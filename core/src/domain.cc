#include "ggk/core/domain.h"

namespace ggk {

std::vector<ActionId> Domain::AllowedActions(StateId s) const {
  std::vector<ActionId> actions;
  for (ActionId a = 0; a < num_actions(); ++a) {
    if (IsAllowed(s, a)) actions.push_back(a);
  }
  return actions;
}

}  // namespace ggk
