// ggk solve: exact V*, Q* and pi* of a domain's true model.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/arm_domain.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/grid_world.h"
#include "ggk/solvers/exact_solver.h"

namespace ggk::cli {
namespace {

struct SolveFlags {
  DomainFlags domain;
  double gamma = 0.9;
  std::string method = "vi";
  std::string sweep = "gauss-seidel-reward-order";
  double tolerance = 1e-12;
  int max_iterations = 100000;
  std::string out;
  bool json = false;
  bool map = false;
};

void WriteSolutionCsv(const std::string& path, const Domain& domain,
                      const ExactSolution& solution) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "state," << domain.CoordinateHeader() << ",is_goal,distance_to_goal,v_star,policy";
    for (ActionId a = 0; a < domain.num_actions(); ++a) out << ",q_" << domain.ActionName(a);
    out << '\n';
    const auto distance = domain.DistanceToGoal();
    fmt::memory_buffer line;
    for (StateId s = 0; s < domain.num_states(); ++s) {
      line.clear();
      auto it = std::back_inserter(line);
      fmt::format_to(it, "{},{},{},", s, domain.CoordinateFields(s), domain.IsGoal(s) ? 1 : 0);
      if (distance[s] >= 0) fmt::format_to(it, "{}", distance[s]);
      fmt::format_to(it, ",{},", solution.v[s]);
      if (solution.policy[s] != kNoAction)
        fmt::format_to(it, "{}", domain.ActionName(solution.policy[s]));
      for (ActionId a = 0; a < domain.num_actions(); ++a) {
        line.push_back(',');
        if (domain.IsAllowed(s, a)) fmt::format_to(it, "{}", solution.q(s, a));
      }
      line.push_back('\n');
      out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
  });
}

void PrintMaps(const GridWorld& maze, const ExactSolution& solution) {
  static const char* const kArrows[4] = {"\u2191", "\u2193", "\u2190", "\u2192"};
  std::cout << "V* (## wall, G goal):\n";
  for (int y = maze.height(); y >= 1; --y) {
    std::string row;
    for (int x = 1; x <= maze.width(); ++x) {
      const StateId s = maze.StateAt(x, y);
      row += s < 0 ? "   ##" : maze.IsGoal(s) ? "    G" : fmt::format(" {:4.2f}", solution.v[s]);
    }
    std::cout << row << '\n';
  }
  std::cout << "optimal policy (lowest-index action on ties):\n";
  for (int y = maze.height(); y >= 1; --y) {
    std::string row;
    for (int x = 1; x <= maze.width(); ++x) {
      const StateId s = maze.StateAt(x, y);
      const ActionId a = s < 0 ? kNoAction : solution.policy[s];
      row += s < 0 ? "#" : maze.IsGoal(s) ? "G" : a == kNoAction ? "." : kArrows[a];
    }
    std::cout << row << '\n';
  }
}

void Run(const SolveFlags& flags) {
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const Mdp mdp = domain->TrueMdp(flags.gamma);
  ExactSolverOptions options;
  options.method = ExactMethodFromString(flags.method);
  options.sweep = ValueIterationSweepFromString(flags.sweep);
  options.tolerance = flags.tolerance;
  options.max_iterations = flags.max_iterations;
  ExactSolverSummary summary;
  const ExactSolution solution = SolveExactly(mdp, options, &summary);
  if (!flags.out.empty()) WriteSolutionCsv(flags.out, *domain, solution);

  const double v_min = solution.v.minCoeff();
  const double v_max = solution.v.maxCoeff();
  // What the model looks like: goals, states that cannot reach one, the longest shortest path.
  int unreachable = 0;
  int max_distance = 0;
  for (int d : domain->DistanceToGoal()) {
    if (d < 0) ++unreachable;
    max_distance = std::max(max_distance, d);
  }
  const auto* arm = dynamic_cast<const ArmDomain*>(domain.get());
  if (flags.json) {
    nlohmann::json j = {{"domain", domain->name()},
                        {"states", mdp.num_states()},
                        {"actions", mdp.num_actions()},
                        {"goal_convention", ToString(domain->goal_convention())},
                        {"gamma", mdp.gamma()},
                        {"method", ToString(options.method)},
                        {"iterations", summary.iterations},
                        {"residual", summary.residual},
                        {"converged", summary.converged},
                        {"time_ms", summary.time_ms},
                        {"v_min", v_min},
                        {"v_max", v_max},
                        {"goals", domain->goals().size()},
                        {"unreachable_states", unreachable},
                        {"max_distance_to_goal", max_distance}};
    if (arm != nullptr) {
      j["grid"] = {arm->theta1().count, arm->theta2().count};
      j["colliding_configurations"] = arm->num_colliding();
    }
    if (const TestProtocol* test = domain->test_protocol()) {
      j["test_starts"] = test->starts.size();
      j["step_cap"] = test->step_cap;
    }
    if (!flags.out.empty()) j["out"] = flags.out;
    std::cout << j.dump() << '\n';
  } else {
    std::cout << fmt::format(
        "{}: {} states, {} actions, goal {}, gamma {}\n"
        "{}\n"
        "iterations {}, residual {:.3g}, time {:.3f} ms, V* in [{:.6g}, {:.6g}]\n",
        domain->name(), mdp.num_states(), mdp.num_actions(), ToString(domain->goal_convention()),
        mdp.gamma(), summary.message, summary.iterations, summary.residual, summary.time_ms, v_min,
        v_max);
    std::cout << fmt::format("{} goals, {} states that cannot reach a goal, largest distance {}\n",
                             domain->goals().size(), unreachable, max_distance);
    if (arm != nullptr) {
      std::cout << fmt::format("arm: {} x {} joint grid, {} colliding configurations\n",
                               arm->theta1().count, arm->theta2().count, arm->num_colliding());
    }
    if (const TestProtocol* test = domain->test_protocol()) {
      std::cout << fmt::format("test: {} starts ({}), step cap {}\n", test->starts.size(),
                               test->kind, test->step_cap);
    }
    if (!flags.out.empty()) std::cout << "wrote " << flags.out << '\n';
  }
  if (flags.map) {
    const auto* maze = dynamic_cast<const GridWorld*>(domain.get());
    if (maze == nullptr) throw InvalidArgument("--map needs a maze domain (--domain maze:PATH)");
    PrintMaps(*maze, solution);
  }
  if (!summary.converged) throw NumericalError(summary.message);
}

}  // namespace

void AddSolveCommand(CLI::App& app) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* command = app.add_subcommand(
      "solve", "Solve a domain's true MDP exactly: V*, Q* and the optimal policy");
  flags->domain.Add(command);
  AddGammaOption(command, flags->gamma);
  command
      ->add_option("--method", flags->method,
                   "Exact method: vi (value iteration) or pi (policy iteration)")
      ->capture_default_str()
      ->check(CLI::IsMember({"vi", "pi"}));
  command
      ->add_option("--sweep", flags->sweep,
                   "Value iteration sweep order: jacobi, gauss-seidel, gauss-seidel-reward-order")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kValueIterationSweepNames)));
  command
      ->add_option("--tolerance", flags->tolerance,
                   "Value iteration stops when a sweep changes no value by more than this")
      ->capture_default_str()
      ->check(Positive());
  command->add_option("--max-iterations", flags->max_iterations, "Cap on sweeps or improvements")
      ->capture_default_str()
      ->check(AtLeast(1));
  command->add_option("--out", flags->out,
                      "CSV file: state,x,y (theta1,theta2 for the "
                      "arm),is_goal,distance_to_goal,v_star,policy,q_<action>...");
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->add_flag("--map", flags->map, "Print V* and the policy as maps (maze domains)");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
