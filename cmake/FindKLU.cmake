# Finds KLU from SuiteSparse (Debian: libsuitesparse-dev, like CHOLMOD): a sparse LU made for small
# systems, 4-6 times faster than Eigen's SparseLU on the mean value maps of the patch layout.
# Defines the imported target KLU::KLU and KLU_FOUND.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
find_library(KLU_LIBRARY klu)
# What libklu needs, for a static libklu.a (a shared one names them itself).
foreach(dependency btf amd colamd suitesparseconfig)
  find_library(KLU_${dependency}_LIBRARY ${dependency})
  if(KLU_${dependency}_LIBRARY)
    list(APPEND KLU_DEPENDENCIES "${KLU_${dependency}_LIBRARY}")
  endif()
  mark_as_advanced(KLU_${dependency}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KLU REQUIRED_VARS KLU_LIBRARY KLU_INCLUDE_DIR)

include(${CMAKE_CURRENT_LIST_DIR}/SuiteSparseTarget.cmake)
if(KLU_FOUND)
  tqm_suitesparse_target(KLU "${KLU_LIBRARY}" "${KLU_INCLUDE_DIR}" ${KLU_DEPENDENCIES})
endif()
mark_as_advanced(KLU_INCLUDE_DIR KLU_LIBRARY)
