#include "ggk/validation/state_table.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/atomic_file.h"
#include "ggk/validation/policy_metrics.h"

namespace ggk {

void WriteStateTable(const std::string& path, const Domain& domain, const ExactSolution& exact,
                     const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "state,x,y,is_goal,v_star,v_hat,policy,optimal_policy,action_optimal\n";
    const auto name = [&](ActionId a) {
      return a == kNoAction ? std::string() : domain.ActionName(a);
    };
    for (StateId s = 0; s < domain.num_states(); ++s) {
      const Eigen::VectorXd c = domain.Coordinates(s);
      const double v_hat = ValueEstimate(domain, q_hat, s);
      const ActionId a = policy[s];
      const bool optimal = IsActionOptimal(exact, s, a);
      out << fmt::format("{},{},{},{},{},{},{},{},{}\n", s, c.size() > 0 ? c[0] : 0.0,
                         c.size() > 1 ? c[1] : 0.0, domain.IsGoal(s) ? 1 : 0, exact.v[s], v_hat,
                         name(a), name(exact.policy[s]), optimal ? 1 : 0);
    }
  });
}

}  // namespace ggk
