cmake_minimum_required(VERSION 3.25)
project(ggk VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Geodesic Gaussian kernels for value-function approximation on graphs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(_ggk_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(_ggk_top ON)
endif()
option(GGK_BUILD_TESTS "Build the GoogleTest suite" ${_ggk_top})
option(GGK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_ggk_top})
option(GGK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GGK_FUZZ "Add libFuzzer coverage and the fuzz harnesses to the sanitizer build (clang)" OFF)
option(GGK_WERROR "Treat compiler warnings on ggk's own targets as errors (CI)" OFF)
if(GGK_FUZZ AND NOT (GGK_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  message(FATAL_ERROR "ggk: GGK_FUZZ=ON needs GGK_SANITIZE=ON and clang (the dev preset sets "
    "all three; this build has GGK_SANITIZE=${GGK_SANITIZE} and ${CMAKE_CXX_COMPILER_ID})")
endif()
# The Python package needs position-independent static libraries; the sanitizer and fuzz builds
# skip it (an ASan-instrumented extension needs an instrumented interpreter), and its tests run
# in the release build.
set(_ggk_python_default ON)
if(GGK_SANITIZE)
  set(_ggk_python_default OFF)
endif()
option(GGK_PYTHON "Build the Python package ggk (pybind11)" ${_ggk_python_default})
# MPI for ggk experiment / reproduce under mpirun (docs/distributed.md). The sanitizer and fuzz
# builds skip it (Open MPI's own allocations would flood LeakSanitizer); its tests run in the
# release build.
option(GGK_MPI "Build ggk experiment with MPI (Open MPI)" ${_ggk_python_default})
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(cmake/GgkBuildTools.cmake)
include(cmake/GgkDependencies.cmake)
include(cmake/GgkTargets.cmake)

add_subdirectory(core)
add_subdirectory(graph)
add_subdirectory(domains)
add_subdirectory(bases)
add_subdirectory(solvers)
add_subdirectory(validation)

add_library(ggk INTERFACE)
add_library(ggk::ggk ALIAS ggk)
target_link_libraries(ggk INTERFACE ggk_core ggk_graph ggk_domains ggk_bases ggk_solvers
  ggk_validation)
set_target_properties(ggk PROPERTIES EXPORT_NAME ggk)
install(TARGETS ggk EXPORT ggkTargets)

# find_package(ggk) for downstream projects: cmake --install build --prefix PREFIX.
include(CMakePackageConfigHelpers)
install(EXPORT ggkTargets NAMESPACE ggk:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ggk)
configure_package_config_file(cmake/ggkConfig.cmake.in ${PROJECT_BINARY_DIR}/ggkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ggk)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ggkConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ggkConfig.cmake ${PROJECT_BINARY_DIR}/ggkConfigVersion.cmake
  cmake/FindSuiteSparse.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ggk)

add_subdirectory(apps)

if(GGK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): the package's pytest suite is a ctest test.
if(GGK_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests/fuzz)
if(GGK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
