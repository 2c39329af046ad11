add_subdirectory(solvers)
add_subdirectory(graph)
add_subdirectory(bases)

# Smoke runs (ctest label smoke): every benchmark family once, at its smallest size, for one short
# repetition, so the programs cannot rot. Measurements are made by hand (docs/performance.md).
if(GGK_BUILD_TESTS)
  function(ggk_benchmark_smoke target filter)
    add_test(NAME smoke_${target}
      COMMAND $<TARGET_FILE:${target}> --benchmark_min_time=0.001 "--benchmark_filter=${filter}")
    set_tests_properties(smoke_${target} PROPERTIES LABELS smoke TIMEOUT 300)
  endfunction()
  ggk_benchmark_smoke(basis_benchmark "^BM_Basis_[A-Za-z_]+/(1000/10|300/40|300)$")
  ggk_benchmark_smoke(exact_solver_benchmark "/10000$")
  ggk_benchmark_smoke(width_tuner_benchmark ".")
  ggk_benchmark_smoke(shortest_path_benchmark "/grid30_")
  ggk_benchmark_smoke(knn_benchmark "/2000/2")
  ggk_benchmark_smoke(lspi_benchmark "^BM_Lspi_[A-Za-z0-9_]+/(300|3000/100)$")
endif()
# The shortest-path benchmark on a user's file (--graph), and refusing a bad one.
if(GGK_BUILD_TESTS)
  add_test(NAME smoke_shortest_path_benchmark_user_graph
    COMMAND $<TARGET_FILE:shortest_path_benchmark> --benchmark_min_time=0.001
            --graph ${PROJECT_SOURCE_DIR}/data/fuzz/dimacs/sutton_samples.gr --sources 3
            "--benchmark_filter=file:")
  set_tests_properties(smoke_shortest_path_benchmark_user_graph PROPERTIES LABELS smoke
    PASS_REGULAR_EXPRESSION "BM_OneToAll_binary/file:sutton_samples.gr.*BM_OneToAll_boost_dijkstra/file:sutton_samples.gr")
  add_test(NAME smoke_shortest_path_benchmark_bad_graph
    COMMAND $<TARGET_FILE:shortest_path_benchmark> --graph ${PROJECT_SOURCE_DIR}/data/fuzz/dimacs/missing.gr)
  set_tests_properties(smoke_shortest_path_benchmark_bad_graph PROPERTIES LABELS smoke
    WILL_FAIL TRUE)
endif()
