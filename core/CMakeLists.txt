ggk_add_module(core
  SOURCES
    src/atomic_file.cc
    src/csv_reader.cc
    src/domain.cc
    src/domain_spec.cc
    src/error.cc
    src/estimated_model.cc
    src/goal_convention.cc
    src/grid_world.cc
    src/json_value.cc
    src/mdp.cc
    src/random.cc
    src/random_maze.cc
    src/random_walk_sampler.cc
    src/sample_set.cc
  DEPENDS Eigen3::Eigen fmt::fmt)
