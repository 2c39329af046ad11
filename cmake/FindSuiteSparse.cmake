# FindSuiteSparse: Debian's SuiteSparse 5.12 ships neither CMake config nor pkg-config files.
#
# Defines the imported targets SuiteSparse::Config, SuiteSparse::CHOLMOD, SuiteSparse::UMFPACK and
# SuiteSparse::SPQR. Each is guarded with if(NOT TARGET ...) because find_package(Ceres) runs its
# own private finder and defines some of them (CHOLMOD, SPQR, Config) itself.
#
# Eigen's CholmodSupport, UmfPackSupport and SPQRSupport include the SuiteSparse headers without a
# prefix, so the header folder (/usr/include/suitesparse on Debian) is on every target's include path.

find_path(SuiteSparse_INCLUDE_DIR NAMES cholmod.h umfpack.h PATH_SUFFIXES suitesparse)

foreach(_ggk_lib suitesparseconfig amd colamd camd ccolamd cholmod umfpack spqr)
  string(TOUPPER ${_ggk_lib} _ggk_up)
  find_library(SuiteSparse_${_ggk_up}_LIBRARY NAMES ${_ggk_lib})
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR SuiteSparse_SUITESPARSECONFIG_LIBRARY
                SuiteSparse_AMD_LIBRARY SuiteSparse_COLAMD_LIBRARY SuiteSparse_CHOLMOD_LIBRARY
                SuiteSparse_UMFPACK_LIBRARY SuiteSparse_SPQR_LIBRARY)

if(SuiteSparse_FOUND)
  function(_ggk_suitesparse_target name library)
    if(NOT TARGET SuiteSparse::${name})
      add_library(SuiteSparse::${name} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${name} PROPERTIES
        IMPORTED_LOCATION "${library}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
      if(ARGN)
        set_property(TARGET SuiteSparse::${name} APPEND PROPERTY INTERFACE_LINK_LIBRARIES ${ARGN})
      endif()
    else()
      # Ceres' finder may define the target without the prefix-less include folder Eigen needs.
      get_target_property(_ggk_aliased SuiteSparse::${name} ALIASED_TARGET)
      if(NOT _ggk_aliased)
        set_property(TARGET SuiteSparse::${name} APPEND PROPERTY
          INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
      endif()
    endif()
  endfunction()
  _ggk_suitesparse_target(Config "${SuiteSparse_SUITESPARSECONFIG_LIBRARY}")
  _ggk_suitesparse_target(CHOLMOD "${SuiteSparse_CHOLMOD_LIBRARY}"
    SuiteSparse::Config "${SuiteSparse_AMD_LIBRARY}" "${SuiteSparse_COLAMD_LIBRARY}")
  _ggk_suitesparse_target(UMFPACK "${SuiteSparse_UMFPACK_LIBRARY}"
    SuiteSparse::CHOLMOD SuiteSparse::Config "${SuiteSparse_AMD_LIBRARY}")
  _ggk_suitesparse_target(SPQR "${SuiteSparse_SPQR_LIBRARY}"
    SuiteSparse::CHOLMOD SuiteSparse::Config)
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR)
