# Helpers shared by every module. Warnings and sanitizers apply to ggk's own targets only
# (no global compiler flags).

add_library(ggk_build_flags INTERFACE)
target_compile_options(ggk_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# __FILE__ (GGK_CHECK messages) and debug info name files relative to the checkout, so no absolute
# path of the build machine ends up in a binary (tests/install/run.sh checks).
target_compile_options(ggk_build_flags INTERFACE
  -ffile-prefix-map=${PROJECT_SOURCE_DIR}/= -ffile-prefix-map=${PROJECT_BINARY_DIR}/=)
# ccache (cmake/GgkBuildTools.cmake) hands the compiler the paths under the checkout relative to
# the build folder (../core/src/x.cc from build/); this map gives them the same names as the
# absolute map above, so a cached object and a fresh one say core/src/x.cc alike.
file(RELATIVE_PATH _ggk_source_from_build ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
if(_ggk_source_from_build MATCHES "^(\\.\\./)*\\.\\.$")
  target_compile_options(ggk_build_flags INTERFACE -ffile-prefix-map=${_ggk_source_from_build}/=)
endif()
target_link_options(ggk_build_flags INTERFACE ${GGK_LINK_OPTIONS})
if(GGK_WERROR)
  target_compile_options(ggk_build_flags INTERFACE -Werror)
endif()
if(GGK_SANITIZE)
  # -O1 as the sanitizer documentation recommends: Eigen at -O0 makes the dense tests 10x slower.
  # -g1 (line tables): the sanitizers' stack traces keep file:line, and the CLI's files compile
  # 28% faster than with full debug information (sp_command.cc: 28 s against 39 s).
  target_compile_options(ggk_build_flags INTERFACE -O1 -g1 -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(ggk_build_flags INTERFACE -fsanitize=address,undefined)
  # Executables without PIE: the instrumented ggk carries 36 MB of relative relocations (ASan's
  # global descriptors, UBSan's type data) that the loader applied at every start, 0.5 s a run
  # against 0.27 s without (measured with `ggk --version`); the CLI tests start it hundreds of
  # times. Objects stay position independent, so shared libraries are unaffected.
  target_link_options(ggk_build_flags INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()

# ggk_fuzz_coverage(<target> [SOURCES <file>...]): with GGK_FUZZ, libFuzzer's coverage
# (-fsanitize=fuzzer-no-link: edge counters and comparison tracing) in the target's units, or only
# in the listed ones. The sanitizer build is the fuzz build (one compile of the libraries for the
# suite and the harnesses), so coverage goes where the harnesses parse, not into the numerics:
# in every unit it made the sanitizer suite 27% slower (218 s against 172 s; two tests past 30 s).
function(ggk_fuzz_coverage target)
  if(NOT GGK_FUZZ)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  if(ARG_SOURCES)
    set_source_files_properties(${ARG_SOURCES} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  else()
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

include(GNUInstallDirs)

# Installs ggk_<name> (exported as ggk::<name>) and its public headers.
function(ggk_install_module name)
  set_target_properties(ggk_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(ggk_${name} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ggk_${name} EXPORT ggkTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# ggk_add_module(<name> SOURCES ... DEPENDS ...): the static library ggk_<name>, aliased
# ggk::<name>, with public headers in <name>/include/ggk/<name>/.
function(ggk_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(ggk_${name} STATIC ${ARG_SOURCES})
  add_library(ggk::${name} ALIAS ggk_${name})
  target_include_directories(ggk_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(ggk_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS}
    $<BUILD_INTERFACE:ggk_build_flags>)
  set_target_properties(ggk_${name} PROPERTIES OUTPUT_NAME ggk_${name})
  ggk_install_module(${name})
endfunction()
