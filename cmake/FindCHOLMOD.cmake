# Finds CHOLMOD from SuiteSparse (Debian: libsuitesparse-dev), which ships neither a CMake config nor a .pc.
# Defines the imported target CHOLMOD::CHOLMOD and CHOLMOD_FOUND.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY CHOLMOD_INCLUDE_DIR)

include(${CMAKE_CURRENT_LIST_DIR}/SuiteSparseTarget.cmake)
if(CHOLMOD_FOUND)
  tqm_suitesparse_target(CHOLMOD "${CHOLMOD_LIBRARY}" "${CHOLMOD_INCLUDE_DIR}"
    "${SUITESPARSE_CONFIG_LIBRARY}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY)
