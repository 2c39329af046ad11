ggk_add_module(core
  SOURCES
    src/atomic_file.cc
    src/continuous_domain.cc
    src/continuous_sample_set.cc
    src/csv_reader.cc
    src/domain.cc
    src/error.cc
    src/estimated_model.cc
    src/goal_convention.cc
    src/input_file.cc
    src/json_value.cc
    src/mdp.cc
    src/merged_transitions.cc
    src/memory_budget.cc
    src/memory_estimate.cc
    src/number_rule.cc
    src/random.cc
    src/random_walk_sampler.cc
    src/sample_set.cc
  DEPENDS Eigen3::Eigen fmt::fmt)

# The parsers the fuzz harnesses reach (tests/fuzz): all of core.
ggk_fuzz_coverage(ggk_core)
