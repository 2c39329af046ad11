ggk_add_module(validation
  SOURCES
    src/continuous_rollout.cc
    src/continuous_trial.cc
    src/experiment.cc
    src/experiment_config.cc
    src/experiment_summary.cc
    src/grid_reference.cc
    src/method_comparison.cc
    src/policy_error_record.cc
    src/policy_metrics.cc
    src/state_table.cc
    src/statistics.cc
    src/trial.cc
    src/trial_diagnostics.cc
    src/trial_queue.cc
    src/trial_table.cc
    src/tuning_benchmark.cc
    src/tuning_comparison.cc
    src/tuned_trial.cc
  DEPENDS ggk::solvers ggk::domains
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
# The config reader the fuzz harnesses reach (tests/fuzz).
ggk_fuzz_coverage(ggk_validation SOURCES src/experiment_config.cc)
