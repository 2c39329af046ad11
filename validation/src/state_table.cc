#include "ggk/validation/state_table.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/atomic_file.h"
#include "ggk/validation/policy_metrics.h"

namespace ggk {

void WriteStateTable(const std::string& path, const Domain& domain, const ExactSolution& exact,
                     const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    // Domains with a policy test add reaches_goal: whether the policy from s enters a goal
    // within the test's step cap.
    const TestProtocol* test = domain.test_protocol();
    out << "state," << domain.CoordinateHeader()
        << ",is_goal,v_star,v_hat,policy,optimal_policy,action_optimal"
        << (test != nullptr ? ",reaches_goal" : "") << ",error";
    for (ActionId a = 0; a < domain.num_actions(); ++a) out << ",q_" << domain.ActionName(a);
    out << '\n';
    const auto name = [&](ActionId a) {
      return a == kNoAction ? std::string() : domain.ActionName(a);
    };
    for (StateId s = 0; s < domain.num_states(); ++s) {
      const double v_hat = ValueEstimate(domain, q_hat, s);
      const ActionId a = policy[s];
      const bool optimal = IsActionOptimal(exact, s, a);
      out << fmt::format("{},{},{},{},{},{},{},{}", s, domain.CoordinateFields(s),
                         domain.IsGoal(s) ? 1 : 0, exact.v[s], v_hat, name(a),
                         name(exact.policy[s]), optimal ? 1 : 0);
      if (test != nullptr) {
        out << (domain.IsGoal(FollowPolicy(domain, policy, s, test->step_cap).back()) ? ",1"
                                                                                      : ",0");
      }
      // |V-hat - V*|, then Q-hat of every action (empty where it is not allowed).
      out << fmt::format(",{}", std::abs(v_hat - exact.v[s]));
      for (ActionId b = 0; b < domain.num_actions(); ++b) {
        out << ',';
        if (domain.IsAllowed(s, b)) out << fmt::format("{}", q_hat(s, b));
      }
      out << '\n';
    }
  });
}

void WriteTrajectory(const std::string& path, const Domain& domain,
                     const std::vector<StateId>& states) {
  const std::vector<std::string> names = domain.DescriptionNames();
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "step,state," << domain.CoordinateHeader() << ",is_goal";
    for (const std::string& name : names) out << ',' << name;
    out << '\n';
    for (std::size_t i = 0; i < states.size(); ++i) {
      const StateId s = states[i];
      out << fmt::format("{},{},{},{}", i, s, domain.CoordinateFields(s), domain.IsGoal(s) ? 1 : 0);
      for (double v : domain.Describe(s)) out << fmt::format(",{}", v);
      out << '\n';
    }
  });
}

}  // namespace ggk
