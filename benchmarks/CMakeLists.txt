add_subdirectory(solvers)
add_subdirectory(graph)
add_subdirectory(bases)
