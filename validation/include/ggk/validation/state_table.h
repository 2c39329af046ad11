#pragma once
/// \file
/// Per-state tables of a learned solution beside the exact one, for value and policy figures.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// Writes, atomically, one row per state: state, the coordinates (x,y for mazes; theta1,theta2
/// for the arm), is_goal,v_star,v_hat,policy,optimal_policy,
/// action_optimal. v_hat = max over allowed a of q_hat(s, a) (0 without allowed actions); policy
/// and optimal_policy are action names (empty in terminal states); action_optimal is 1 when
/// Q*(s, policy(s)) is within 1e-9 relative of V*(s). Domains with a policy test (the arm) add
/// reaches_goal: 1 when the policy from s enters a goal within the test's step cap. Then error =
/// |v_hat - v_star| and q_<action> for every action (Q-hat; empty where the action is not
/// allowed). \throws IoError.
void WriteStateTable(const std::string& path, const Domain& domain, const ExactSolution& exact,
                     const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy);

/// Writes, atomically, a path of states (FollowPolicy's): step,state, the coordinates, is_goal and
/// the domain's description columns (the arm: elbow_x,elbow_y,hand_x,hand_y). \throws IoError.
void WriteTrajectory(const std::string& path, const Domain& domain,
                     const std::vector<StateId>& states);

}  // namespace ggk
