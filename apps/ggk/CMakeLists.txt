add_executable(ggk_cli
  main.cc
  basis_command.cc
  domain_flags.cc
  experiment_command.cc
  flag_checks.cc
  graph_command.cc
  lspi_command.cc
  sample_command.cc
  solve_command.cc
  sp_command.cc
  tune_command.cc)
set_target_properties(ggk_cli PROPERTIES OUTPUT_NAME ggk RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(ggk_cli PRIVATE ggk::ggk CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  ggk_build_flags)
target_compile_definitions(ggk_cli PRIVATE GGK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
