// Example: read a maze, solve it exactly, and walk the optimal policy from the start cell.
// Built and run by ctest (docs_example_solve_maze), so it cannot drift from the library.
//
//   build/docs/examples/solve_maze data/mazes/sutton.txt

#include <cstdio>

#include "ggk/core/error.h"
#include "ggk/domains/grid_world.h"
#include "ggk/solvers/exact_solver.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: solve_maze MAZE.txt\n");
    return 2;
  }
  try {
    const ggk::GridWorld maze = ggk::GridWorld::FromFile(argv[1]);
    const ggk::Mdp mdp = maze.TrueMdp(/*gamma=*/0.9);
    ggk::ExactSolverSummary summary;
    const ggk::ExactSolution solution = ggk::SolveExactly(mdp, ggk::ExactSolverOptions(), &summary);
    std::printf("%s\n", summary.message.c_str());

    ggk::StateId s = maze.start().value_or(0);
    ggk::Rng rng(0);  // unused by the deterministic maze, required by the interface
    int steps = 0;
    while (!maze.IsGoal(s)) {
      const ggk::ActionId a = solution.policy[s];
      std::printf("(%d, %d) V* = %.4f, go %s\n", maze.x(s), maze.y(s), solution.v[s],
                  maze.ActionName(a).c_str());
      s = maze.Step(s, a, rng).next;
      ++steps;
    }
    std::printf("reached the goal in %d steps (BFS distance %d)\n", steps,
                maze.DistanceToGoal()[maze.start().value_or(0)]);
    return steps == maze.DistanceToGoal()[maze.start().value_or(0)] ? 0 : 1;
  } catch (const ggk::Error& e) {
    std::fprintf(stderr, "solve_maze: %s\n", e.what());
    return 2;
  }
}
