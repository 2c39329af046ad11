# Fuzz harnesses of the parsers (docs/reliability.md). Each harness is one LLVMFuzzerTestOneInput:
# - in every build, fuzz_<name>_replay links it with replay_main.cc and ctest runs it on its seed
#   corpus (label fuzz-corpus), so the corpora are regression tests;
# - in the sanitizer build with -DGGK_FUZZ=ON (the dev preset: clang), fuzz_<name> also links it
#   with libFuzzer for coverage-guided fuzzing (scripts/fuzz), on the same instrumented libraries
#   that the sanitizer suite tests (coverage in the parsers' units: ggk_fuzz_coverage).
set(_ggk_fuzz_corpora
  "experiment_config|${PROJECT_SOURCE_DIR}/data/experiments ${PROJECT_SOURCE_DIR}/data/fuzz/experiment_config"
  "maze|${PROJECT_SOURCE_DIR}/data/mazes"
  "graph_files|${PROJECT_SOURCE_DIR}/data/fuzz/dimacs ${PROJECT_SOURCE_DIR}/data/fuzz/matrix_market"
  "pairs|${PROJECT_SOURCE_DIR}/data/fuzz/pairs"
  "sample_csv|${PROJECT_SOURCE_DIR}/data/fuzz/samples"
  "continuous_inputs|${PROJECT_SOURCE_DIR}/data/fuzz/continuous"
  "arm_geometry|${PROJECT_SOURCE_DIR}/data/arm ${PROJECT_SOURCE_DIR}/data/fuzz/arm")
foreach(entry IN LISTS _ggk_fuzz_corpora)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 corpus)
  separate_arguments(corpus)
  if(GGK_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cc)
    target_link_libraries(fuzz_${name} PRIVATE ggk::ggk ggk_build_flags)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    ggk_fuzz_coverage(fuzz_${name})
  endif()
  add_executable(fuzz_${name}_replay fuzz_${name}.cc replay_main.cc)
  target_link_libraries(fuzz_${name}_replay PRIVATE ggk::ggk ggk_build_flags)
  if(GGK_BUILD_TESTS)
    add_test(NAME fuzz_corpus_${name} COMMAND fuzz_${name}_replay ${corpus})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "fuzz-corpus;fuzz")
  endif()
  set_property(GLOBAL APPEND PROPERTY GGK_FUZZ_CORPORA "${name}=${corpus}")
endforeach()
