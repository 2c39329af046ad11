add_executable(exact_solver_benchmark exact_solver_benchmark.cc)
target_link_libraries(exact_solver_benchmark PRIVATE ggk::ggk benchmark::benchmark ggk_build_flags)
add_executable(width_tuner_benchmark width_tuner_benchmark.cc)
target_link_libraries(width_tuner_benchmark PRIVATE ggk::ggk benchmark::benchmark ggk_build_flags)
target_compile_definitions(width_tuner_benchmark PRIVATE GGK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_executable(lspi_benchmark lspi_benchmark.cc)
target_link_libraries(lspi_benchmark PRIVATE ggk::ggk benchmark::benchmark ggk_build_flags)
# The dense copy of a basis is the tests' oracle (tests/testing/dense_copy_basis.h).
target_include_directories(lspi_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests)
