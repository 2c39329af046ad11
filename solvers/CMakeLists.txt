ggk_add_module(solvers
  SOURCES
    src/continuous_lspi.cc
    src/continuous_model.cc
    src/exact_solution.cc
    src/estimated_policy_value.cc
    src/exact_solver.cc
    src/lspi.cc
    src/lstdq.cc
    src/policy_iteration.cc
    src/value_iteration.cc
    src/width_objective.cc
    src/width_search.cc
    src/width_tuner.cc
  DEPENDS ggk::bases
  PRIVATE_DEPENDS SuiteSparse::UMFPACK SuiteSparse::SPQR Ceres::ceres)
# The model reader the fuzz harnesses reach (tests/fuzz), not the solvers.
ggk_fuzz_coverage(ggk_solvers SOURCES src/continuous_model.cc)
