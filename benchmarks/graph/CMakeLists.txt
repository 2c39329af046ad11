add_executable(shortest_path_benchmark shortest_path_benchmark.cc)
target_link_libraries(shortest_path_benchmark PRIVATE ggk::ggk benchmark::benchmark Boost::headers ggk_build_flags)
add_executable(knn_benchmark knn_benchmark.cc)
target_link_libraries(knn_benchmark PRIVATE ggk::ggk benchmark::benchmark ggk_build_flags)
