// ggk solve: exact V*, Q* and pi* of a domain's true model.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/domains/arm_domain.h"
#include "ggk/domains/deterministic_domain.h"
#include "ggk/domains/grid_world.h"
#include "ggk/graph/components.h"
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

// The shape of a finite domain's state space: the connected components of its moves (a move and
// its reverse are one edge; a stochastic domain's moves are its true model's transitions) and, for
// the arm, the regions of colliding configurations in the joint grid (4-neighbour) and how many of
// them touch an edge of the joint ranges.
struct Topology {
  int components = 0;
  int largest_component = 0;
  int obstacle_regions = 0;
  int obstacle_regions_at_edge = 0;
};

Topology TopologyOf(const Domain& domain) {
  Topology topology;
  std::vector<Arc> edges;
  if (const auto* moves = dynamic_cast<const DeterministicDomain*>(&domain)) {
    for (StateId s = 0; s < moves->num_states(); ++s) {
      for (ActionId a = 0; a < moves->num_actions(); ++a) {
        const StateId next = moves->Successor(s, a);
        if (next >= 0) edges.push_back({static_cast<NodeId>(s), static_cast<NodeId>(next), 1.0});
      }
    }
  } else {
    // A stochastic domain (the chain walk): every transition of its true model with a non-zero
    // probability; the model is freed before the solve builds its own.
    const Mdp mdp = domain.TrueMdp(0.0);
    for (ActionId a = 0; a < mdp.num_actions(); ++a) {
      const Mdp::TransitionMatrix& p = mdp.transitions(a);
      for (int s = 0; s < p.outerSize(); ++s) {
        for (Mdp::TransitionMatrix::InnerIterator it(p, s); it; ++it) {
          if (it.value() > 0.0 && it.col() != s)
            edges.push_back({static_cast<NodeId>(s), static_cast<NodeId>(it.col()), 1.0});
        }
      }
    }
  }
  std::vector<int> sizes;
  ComponentLabels(
      Graph::Undirected(static_cast<NodeId>(domain.num_states()), std::move(edges), domain.name()),
      &sizes);
  topology.components = static_cast<int>(sizes.size());
  topology.largest_component = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  const auto* arm = dynamic_cast<const ArmDomain*>(&domain);
  if (arm == nullptr) return topology;
  const int rows = arm->theta1().count;
  const int columns = arm->theta2().count;
  std::vector<int> cell(static_cast<std::size_t>(rows) * columns, -1);  // -1: free
  std::vector<std::pair<int, int>> colliding;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j) {
      if (arm->StateAtIndex(i, j) >= 0) continue;
      cell[static_cast<std::size_t>(i) * columns + j] = static_cast<int>(colliding.size());
      colliding.emplace_back(i, j);
    }
  }
  const auto at = [&](int i, int j) { return cell[static_cast<std::size_t>(i) * columns + j]; };
  std::vector<Arc> touching;
  for (const auto& [i, j] : colliding) {
    const auto u = static_cast<NodeId>(at(i, j));
    if (i + 1 < rows && at(i + 1, j) >= 0)
      touching.push_back({u, static_cast<NodeId>(at(i + 1, j)), 1.0});
    if (j + 1 < columns && at(i, j + 1) >= 0)
      touching.push_back({u, static_cast<NodeId>(at(i, j + 1)), 1.0});
  }
  std::vector<int> region_sizes;
  const std::vector<int> region =
      ComponentLabels(Graph::Undirected(static_cast<NodeId>(colliding.size()), std::move(touching),
                                        "colliding configurations"),
                      &region_sizes);
  std::vector<std::uint8_t> at_edge(region_sizes.size(), 0);
  for (std::size_t k = 0; k < colliding.size(); ++k) {
    const auto [i, j] = colliding[k];
    if (i == 0 || j == 0 || i == rows - 1 || j == columns - 1) at_edge[region[k]] = 1;
  }
  topology.obstacle_regions = static_cast<int>(at_edge.size());
  topology.obstacle_regions_at_edge =
      static_cast<int>(std::count(at_edge.begin(), at_edge.end(), std::uint8_t{1}));
  return topology;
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
  // Before the true model: the moves' graph is freed before the model is built.
  const Topology topology = TopologyOf(*domain);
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
                        {"max_distance_to_goal", max_distance},
                        {"components", topology.components},
                        {"largest_component", topology.largest_component}};
    if (arm != nullptr) {
      j["grid"] = {arm->theta1().count, arm->theta2().count};
      j["colliding_configurations"] = arm->num_colliding();
      j["obstacle_regions"] = topology.obstacle_regions;
      j["obstacle_regions_at_edge"] = topology.obstacle_regions_at_edge;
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
    std::cout << fmt::format("{} connected component{} of the moves, the largest of {} states\n",
                             topology.components, topology.components == 1 ? "" : "s",
                             topology.largest_component);
    if (arm != nullptr) {
      std::cout << fmt::format(
          "arm: {} x {} joint grid, {} colliding configurations in {} region{} ({} touching an "
          "edge of the joint ranges)\n",
          arm->theta1().count, arm->theta2().count, arm->num_colliding(), topology.obstacle_regions,
          topology.obstacle_regions == 1 ? "" : "s", topology.obstacle_regions_at_edge);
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
