add_subdirectory(solvers)
