include(GoogleTest)

add_library(ggk_testing INTERFACE)
target_include_directories(ggk_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ggk_testing INTERFACE
  GGK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GGK_BINARY="$<TARGET_FILE:ggk_cli>")
target_link_libraries(ggk_testing INTERFACE ggk::ggk GTest::gtest_main GTest::gmock fmt::fmt
  ggk_build_flags)

# ggk_add_test(<module> <name>): tests/<module>/<name>_test.cc as its own executable.
function(ggk_add_test module name)
  add_executable(${module}_${name}_test ${module}/${name}_test.cc)
  target_link_libraries(${module}_${name}_test PRIVATE ggk_testing ${ARGN})
  gtest_discover_tests(${module}_${name}_test TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60)
endfunction()

ggk_add_test(core random)
ggk_add_test(core mdp)
ggk_add_test(core grid_world)
ggk_add_test(core arm_domain)
ggk_add_test(core random_maze)
ggk_add_test(core sample_set)
ggk_add_test(core random_walk_sampler)
ggk_add_test(core estimated_model)
ggk_add_test(core atomic_file)
ggk_add_test(core json_value nlohmann_json::nlohmann_json)
ggk_add_test(graph graph)
ggk_add_test(graph fibonacci_heap)
ggk_add_test(graph shortest_path_engine)
ggk_add_test(graph landmark_index)
ggk_add_test(graph graph_file)
ggk_add_test(graph graph_builders)
ggk_add_test(bases center_selection)
ggk_add_test(bases geodesic_gaussian_basis)
ggk_add_test(bases laplacian_eigen_basis)
ggk_add_test(bases diffusion_wavelet_basis)
ggk_add_test(bases state_action_basis)
ggk_add_test(solvers exact_solution)
ggk_add_test(solvers greedy_policy)
ggk_add_test(solvers lstdq)
ggk_add_test(solvers lspi)
ggk_add_test(solvers width_tuner)
ggk_add_test(validation policy_metrics)
ggk_add_test(validation experiment)
ggk_add_test(validation experiment_config)
ggk_add_test(solvers value_iteration)
ggk_add_test(solvers policy_iteration)
ggk_add_test(apps cli nlohmann_json::nlohmann_json)
add_dependencies(apps_cli_test ggk_cli)

# Examples shown in the docs are built and run here.
add_subdirectory(${PROJECT_SOURCE_DIR}/docs/examples ${PROJECT_BINARY_DIR}/docs/examples)
ggk_add_test(apps sp_cli nlohmann_json::nlohmann_json)
add_dependencies(apps_sp_cli_test ggk_cli)
ggk_add_test(apps basis_cli nlohmann_json::nlohmann_json)
ggk_add_test(apps arm_cli nlohmann_json::nlohmann_json)
add_dependencies(apps_basis_cli_test ggk_cli)
ggk_add_test(apps lspi_cli nlohmann_json::nlohmann_json)
add_dependencies(apps_lspi_cli_test ggk_cli)
ggk_add_test(apps hardening_cli)
add_dependencies(apps_hardening_cli_test ggk_cli)

# find_package(ggk) from an install prefix works for a downstream project (labelled slow: it
# configures and builds a second project). Not in sanitizer builds: their static libraries need
# the sanitizer runtime, which a plain downstream build does not link.
if(NOT GGK_SANITIZE)
  add_test(NAME install_find_package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_find_package PROPERTIES LABELS slow)
endif()
