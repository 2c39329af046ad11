# The Python package ggk: the extension module _ggk (pybind11) and the pure-Python files, laid out
# in ${PROJECT_BINARY_DIR}/python/ggk so that PYTHONPATH=build/python imports it from the build
# tree, and installed into the interpreter's site-packages (GGK_PYTHON_INSTALL_DIR under the
# install prefix).

pybind11_add_module(ggk_python MODULE NO_EXTRAS
  src/module.cc
  src/bind_errors.cc
  src/bind_domains.cc
  src/bind_graphs.cc
  src/bind_bases.cc
  src/bind_learning.cc
  src/bind_continuous.cc
  src/bind_continuous_bases.cc
  src/bind_environments.cc)
target_link_libraries(ggk_python PRIVATE ggk::ggk ggk_build_flags)
set_target_properties(ggk_python PROPERTIES
  OUTPUT_NAME _ggk
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/ggk)

set(_ggk_python_files __init__.py _bases.py _environments.py _graphs.py)
set(_ggk_python_copies "")
foreach(file ${_ggk_python_files})
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/python/ggk/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ggk/${file}
            ${PROJECT_BINARY_DIR}/python/ggk/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ggk/${file})
  list(APPEND _ggk_python_copies ${PROJECT_BINARY_DIR}/python/ggk/${file})
endforeach()
add_custom_target(ggk_python_files ALL DEPENDS ${_ggk_python_copies})
add_dependencies(ggk_python ggk_python_files)

install(TARGETS ggk_python LIBRARY DESTINATION ${GGK_PYTHON_INSTALL_DIR}/ggk)
list(TRANSFORM _ggk_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ggk/)
install(FILES ${_ggk_python_files} DESTINATION ${GGK_PYTHON_INSTALL_DIR}/ggk)

# The pytest suite (python/tests) against this build's module and ggk binary.
if(GGK_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GGK_SOURCE=${PROJECT_SOURCE_DIR};GGK_BINARY=$<TARGET_FILE:ggk_cli>;MPLBACKEND=Agg"
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
# The Python benchmarks (docs/performance.md) run once on small inputs so that they keep working.
if(GGK_BUILD_TESTS)
  add_test(NAME python_benchmark_smoke_overhead
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/benchmarks/python/python_overhead.py
            --repetitions 3)
  add_test(NAME python_benchmark_smoke_shortest_paths
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/benchmarks/python/shortest_paths_vs_scipy.py
            --side 60 --repetitions 2)
  set_tests_properties(python_benchmark_smoke_overhead python_benchmark_smoke_shortest_paths
    PROPERTIES LABELS "smoke;python" ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
