// Uses the installed library: exact solution and a GGK basis of a small maze.
#include <cstdio>

#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/domains/grid_graph.h"
#include "ggk/domains/grid_world.h"
#include "ggk/solvers/exact_solver.h"

int main() {
  const ggk::GridWorld maze = ggk::GridWorld::FromString("...\n.#.\n..G\n", "consumer");
  const ggk::ExactSolution exact = ggk::SolveExactly(maze.TrueMdp(0.9), ggk::ExactSolverOptions());
  ggk::GeodesicGaussianBasis::Options options;
  options.sigma = 1.0;
  const ggk::GeodesicGaussianBasis basis(ggk::BuildGridGraph(maze), {maze.goals()[0]}, options);
  std::printf("V*(0) = %.6f, K(0, goal) = %.6f\n", exact.v[0], basis.values()(0, 0));
  return exact.v[0] > 0.0 && basis.values()(0, 0) > 0.0 ? 0 : 1;
}
