#include "ggk/solvers/exact_solver.h"

#include <fmt/format.h>

#include "ggk/core/error.h"
#include "ggk/solvers/policy_iteration.h"

namespace ggk {

std::string ToString(ExactMethod method) {
  return method == ExactMethod::kValueIteration ? "vi" : "pi";
}

ExactMethod ExactMethodFromString(std::string_view text) {
  if (text == "vi" || text == "value-iteration") return ExactMethod::kValueIteration;
  if (text == "pi" || text == "policy-iteration") return ExactMethod::kPolicyIteration;
  throw InvalidArgument(fmt::format("exact method '{}' is unknown: use vi or pi", text));
}

ExactSolution SolveExactly(const Mdp& mdp, const ExactSolverOptions& options,
                           ExactSolverSummary* summary) {
  if (options.method == ExactMethod::kPolicyIteration) {
    PolicyIteration::Options pi;
    pi.max_iterations = options.max_iterations;
    return PolicyIteration(pi).Solve(mdp, summary);
  }
  ValueIteration::Options vi;
  vi.tolerance = options.tolerance;
  vi.max_iterations = options.max_iterations;
  vi.sweep = options.sweep;
  return ValueIteration(vi).Solve(mdp, summary);
}

}  // namespace ggk
