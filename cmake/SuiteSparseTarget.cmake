# tqm_suitesparse_target(NAME LIBRARY INCLUDE_DIR [LINKED...]): the imported target NAME::NAME of a
# SuiteSparse library a Find module here has found (Debian's SuiteSparse ships no CMake config):
# its file, its headers and the libraries it needs.
function(tqm_suitesparse_target name library include_dir)
  if(NOT TARGET ${name}::${name})
    add_library(${name}::${name} UNKNOWN IMPORTED)
    set_target_properties(${name}::${name} PROPERTIES
      IMPORTED_LOCATION "${library}"
      INTERFACE_INCLUDE_DIRECTORIES "${include_dir}"
      INTERFACE_LINK_LIBRARIES "${ARGN}")
  endif()
endfunction()
