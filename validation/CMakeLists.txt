ggk_add_module(validation
  SOURCES
    src/policy_metrics.cc
    src/trial.cc
  DEPENDS ggk::solvers)
