add_executable(ggk_cli
  main.cc
  basis_command.cc
  compare_command.cc
  domain_flags.cc
  experiment_command.cc
  flag_checks.cc
  graph_command.cc
  continuous_lspi_command.cc
  lspi_command.cc
  maze_command.cc
  mpi_session.cc
  policy_command.cc
  progress_lines.cc
  reference_command.cc
  sample_command.cc
  solve_command.cc
  sp_command.cc
  tune_command.cc)
set_target_properties(ggk_cli PROPERTIES OUTPUT_NAME ggk RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(ggk_cli PRIVATE ggk::ggk CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  ggk_build_flags)
# Under mpirun the experiment runner spreads trials over ranks (mpi_trial_queue.cc); MPI stays a
# dependency of the command line only, not of the libraries or the Python package.
if(GGK_MPI)
  target_sources(ggk_cli PRIVATE mpi_trial_queue.cc)
  target_link_libraries(ggk_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ggk_cli PRIVATE GGK_HAVE_MPI=1)
else()
  target_compile_definitions(ggk_cli PRIVATE GGK_HAVE_MPI=0)
endif()
# The binary finds the paper's mazes and configs at <its folder>/../share/ggk/data: installed, that
# is PREFIX/share/ggk/data; in the build tree a link to the source tree's data/. No absolute path
# is compiled in.
install(TARGETS ggk_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/mazes ${PROJECT_SOURCE_DIR}/data/arm
        ${PROJECT_SOURCE_DIR}/data/khepera ${PROJECT_SOURCE_DIR}/data/tuning
        ${PROJECT_SOURCE_DIR}/data/experiments
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ggk/data)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/ggk)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/share/ggk/data SYMBOLIC)
