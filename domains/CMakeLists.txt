# The domains (issue 33): the paper's mazes, arm and Khepera, the classic testbeds, and the one
# registry that names them (domain_spec.h). One floor above core and graph (the grid graphs of
# mazes); bases and solvers never include it, validation and the applications do.
ggk_add_module(domains
  SOURCES
    src/acrobot.cc
    src/arm_domain.cc
    src/arm_geometry.cc
    src/chain_walk.cc
    src/deterministic_domain.cc
    src/domain_parameters.cc
    src/domain_spec.cc
    src/grid_components.cc
    src/grid_graph.cc
    src/grid_world.cc
    src/inverted_pendulum.cc
    src/khepera_arena.cc
    src/khepera_domain.cc
    src/mountain_car.cc
    src/noisy_domain.cc
    src/noisy_observations.cc
    src/pinball.cc
    src/puddle_world.cc
    src/random_maze.cc
    src/room_maze.cc
    src/state_space_domain.cc
    src/true_model_memory.cc
    src/wall_room.cc
  DEPENDS ggk::core ggk::graph)
ggk_fuzz_coverage(ggk_domains)
