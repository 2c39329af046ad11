add_executable(solve_maze solve_maze.cc)
target_link_libraries(solve_maze PRIVATE ggk::ggk ggk_build_flags)
add_test(NAME docs_example_solve_maze
  COMMAND solve_maze ${PROJECT_SOURCE_DIR}/data/mazes/sutton.txt)
add_executable(continuous_pipeline continuous_pipeline.cc)
target_link_libraries(continuous_pipeline PRIVATE ggk::ggk ggk_build_flags)
add_test(NAME docs_example_continuous_pipeline COMMAND continuous_pipeline --seeds 2)
set_tests_properties(docs_example_solve_maze docs_example_continuous_pipeline PROPERTIES LABELS docs)
