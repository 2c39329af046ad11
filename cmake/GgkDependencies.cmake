# Finds every dependency through find_package and imported targets. A missing dependency does not
# stop configure at the first failure: all are collected and configure fails once, printing the
# exact apt-get line (scripts/bootstrap installs the same list).

set(_ggk_missing_packages "")
macro(ggk_find name debian_packages)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    list(APPEND _ggk_missing_packages ${debian_packages})
  endif()
endmacro()

ggk_find(Eigen3 libeigen3-dev 3.4 NO_MODULE)
if(Eigen3_FOUND)
  ggk_find(Spectra libspectra-dev 1.0)
endif()
ggk_find(Ceres libceres-dev 2.1)
ggk_find(SuiteSparse libsuitesparse-dev)
ggk_find(CLI11 libcli11-dev 2.1)
ggk_find(nlohmann_json nlohmann-json3-dev 3.10)
ggk_find(fmt libfmt-dev)
ggk_find(nanoflann libnanoflann-dev)
find_package(Threads REQUIRED)
if(GGK_BUILD_TESTS)
  ggk_find(GTest "libgtest-dev;libgmock-dev")
endif()
if(GGK_BUILD_BENCHMARKS)
  ggk_find(benchmark libbenchmark-dev)
  # Boost.Graph: the side-by-side anchor of the shortest-path benchmarks (and nothing else).
  ggk_find(Boost libboost-graph-dev 1.74)
endif()

if(GGK_MPI)
  ggk_find(MPI "libopenmpi-dev;openmpi-bin" COMPONENTS CXX)
endif()

if(GGK_PYTHON)
  # Debian's python3-numpy, python3-scipy and python3-pybind11 serve the system interpreter; a
  # python3 earlier on PATH (pyenv, a virtualenv) has none of them. -DPython3_EXECUTABLE=...
  # chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  ggk_find(Python3 "python3-dev;python3-numpy" COMPONENTS Interpreter Development.Module)
  ggk_find(pybind11 "pybind11-dev;python3-pybind11" CONFIG)
  if(Python3_FOUND AND NOT DEFINED GGK_PYTHON_INSTALL_DIR)
    # The interpreter's site-packages relative to its prefix (Debian: lib/python3.X/dist-packages
    # under /usr/local), so that cmake --install --prefix P puts the package under P.
    execute_process(
      COMMAND ${Python3_EXECUTABLE} -c
        "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '', 'base': ''}); print(p.lstrip('/').removeprefix('local/'))"
      OUTPUT_VARIABLE _ggk_site OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(GGK_PYTHON_INSTALL_DIR "${_ggk_site}" CACHE STRING
      "Where cmake --install puts the package ggk, relative to the install prefix")
  endif()
endif()

if(_ggk_missing_packages)
  list(REMOVE_DUPLICATES _ggk_missing_packages)
  list(JOIN _ggk_missing_packages " " _ggk_line)
  message(FATAL_ERROR
    "ggk: missing build dependencies. Install them with\n"
    "  apt-get install -y --no-install-recommends ${_ggk_line}\n"
    "or run scripts/bootstrap, then configure again.")
endif()
