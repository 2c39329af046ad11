add_executable(basis_benchmark basis_benchmark.cc)
target_link_libraries(basis_benchmark PRIVATE ggk::ggk benchmark::benchmark ggk_build_flags)
