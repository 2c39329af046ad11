#pragma once
/// \file
/// Per-state tables of a learned solution beside the exact one, for value and policy figures.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// Writes, atomically, one row per state: state,x,y,is_goal,v_star,v_hat,policy,optimal_policy,
/// action_optimal. v_hat = max over allowed a of q_hat(s, a) (0 without allowed actions); policy
/// and optimal_policy are action names (empty in terminal states); action_optimal is 1 when
/// Q*(s, policy(s)) is within 1e-9 relative of V*(s). \throws IoError.
void WriteStateTable(const std::string& path, const Domain& domain, const ExactSolution& exact,
                     const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy);

}  // namespace ggk
