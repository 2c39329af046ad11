# Build speed (docs/performance.md, "Build"): a compiler cache and a fast linker, both optional.
# Included before any target is defined; nothing here changes what is compiled, only how fast.
#
# GGK_CCACHE (default ON): compile through ccache when it is installed. The launcher sets ccache's
# configuration itself, so a build started by hand (cmake --build build) caches exactly like
# scripts/test and .ci/run do:
#   - base_dir at this checkout's root and hash_dir off: a second clone in another folder (CI's
#     fresh clone) hits the objects of the first; ccache rewrites the absolute paths under the root
#     into paths relative to the build folder, so the compiler sees the same command in both;
#   - compiler_check by content: a reinstalled compiler of the same bytes still hits;
#   - max_size 5 GB (release, sanitizer and fuzz builds of ggk take about 1.5 GB).
# The cache itself is ccache's default folder (~/.cache/ccache), shared by every checkout of the
# same user; CCACHE_DIR moves it.
#
# No precompiled headers: measured file by file (docs/performance.md, "Build") they saved about
# 1 s of a 3-5 s test file and slowed files that did not need their headers (GCC performs the
# instantiations of the header's inline code again in every unit), and the .gch that GCC writes
# differs between two checkouts, so every unit using it missed the cache in CI's clone.
#
# GGK_LINKER (default auto): mold where it is installed, lld otherwise, the compiler's default
# linker when neither links a test program. ggk_build_flags carries the choice, so it applies to
# every ggk executable and to the Python module, not to a downstream project.

option(GGK_CCACHE "Compile through ccache when it is installed" ON)
set(GGK_LINKER auto CACHE STRING "Linker for ggk's programs: auto, mold, lld or default")
set_property(CACHE GGK_LINKER PROPERTY STRINGS auto mold lld default)

if(GGK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(GGK_CCACHE_PROGRAM ccache)
  if(GGK_CCACHE_PROGRAM)
    set(_ggk_ccache_launcher env
      CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=true
      CCACHE_COMPILERCHECK=content
      CCACHE_MAXSIZE=5G
      ${GGK_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${_ggk_ccache_launcher})
    set(CMAKE_C_COMPILER_LAUNCHER ${_ggk_ccache_launcher})
    message(STATUS "ggk: compiling through ${GGK_CCACHE_PROGRAM} (base_dir ${PROJECT_SOURCE_DIR})")
  else()
    message(STATUS "ggk: ccache not found, compiling without a cache (scripts/bootstrap installs it)")
  endif()
endif()

# -fuse-ld=NAME is kept only if a C++ program links with it (check_cxx_source_compiles links).
include(CheckCXXSourceCompiles)
function(_ggk_linker_works name result)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fuse-ld=${name})
  set(CMAKE_REQUIRED_QUIET ON)
  check_cxx_source_compiles("int main() { return 0; }" ${result})
  set(${result} ${${result}} PARENT_SCOPE)
endfunction()

set(GGK_LINK_OPTIONS "")
set(_ggk_linker_candidates "")
if(GGK_LINKER STREQUAL auto)
  set(_ggk_linker_candidates mold lld)
elseif(GGK_LINKER STREQUAL mold OR GGK_LINKER STREQUAL lld)
  set(_ggk_linker_candidates ${GGK_LINKER})
elseif(NOT GGK_LINKER STREQUAL default)
  message(FATAL_ERROR "ggk: GGK_LINKER must be auto, mold, lld or default, not '${GGK_LINKER}'")
endif()
set(GGK_LINKER_USED default)
foreach(_ggk_candidate IN LISTS _ggk_linker_candidates)
  string(TOUPPER ${_ggk_candidate} _ggk_upper)
  _ggk_linker_works(${_ggk_candidate} GGK_LINKER_${_ggk_upper}_WORKS)
  if(GGK_LINKER_${_ggk_upper}_WORKS)
    set(GGK_LINK_OPTIONS -fuse-ld=${_ggk_candidate})
    set(GGK_LINKER_USED ${_ggk_candidate})
    break()
  endif()
endforeach()
if(NOT GGK_LINKER STREQUAL auto AND NOT GGK_LINKER STREQUAL default
   AND GGK_LINKER_USED STREQUAL default)
  message(FATAL_ERROR "ggk: GGK_LINKER=${GGK_LINKER} but ${CMAKE_CXX_COMPILER} cannot link with "
    "-fuse-ld=${GGK_LINKER} (install the Debian package ${GGK_LINKER}, or use auto)")
endif()
message(STATUS "ggk: linking with ${GGK_LINKER_USED}")
