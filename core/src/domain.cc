#include "ggk/core/domain.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ggk {

std::vector<ActionId> Domain::AllowedActions(StateId s) const {
  std::vector<ActionId> actions;
  for (ActionId a = 0; a < num_actions(); ++a) {
    if (IsAllowed(s, a)) actions.push_back(a);
  }
  return actions;
}

std::vector<StateId> Domain::StartStates() const {
  std::vector<StateId> starts;
  for (StateId s = 0; s < num_states(); ++s) {
    if (IsGoal(s)) continue;
    for (ActionId a = 0; a < num_actions(); ++a) {
      if (IsAllowed(s, a)) {
        starts.push_back(s);
        break;
      }
    }
  }
  return starts;
}

std::string Domain::CoordinateHeader() const {
  return fmt::format("{}", fmt::join(CoordinateNames(), ","));
}

std::string Domain::CoordinateFields(StateId s) const {
  const Eigen::VectorXd c = Coordinates(s);
  return fmt::format("{}", fmt::join(c.data(), c.data() + c.size(), ","));
}

}  // namespace ggk
