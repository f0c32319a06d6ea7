# CHOLMOD (SuiteSparse, Debian: libsuitesparse-dev) for the sparse Cholesky
# of the N-RoSy relaxation (tsNRoSyRelaxation.h, through Eigen's
# CholmodSupport): its supernodal factorization is about 3x faster than
# Eigen's SimplicialLDLT on surface meshes. Optional: without it the
# relaxation uses SimplicialLDLT. Included by the top-level CMakeLists.txt and
# by Testing/Core's stand-alone build, so that every translation unit that
# includes the header sees the same TENSORSCOPE_HAS_CHOLMOD.
#
# Sets TENSORSCOPE_CHOLMOD_FOUND, TENSORSCOPE_CHOLMOD_INCLUDE_DIR and
# TENSORSCOPE_CHOLMOD_LIBRARY.
option(TENSORSCOPE_USE_CHOLMOD "Use SuiteSparse's CHOLMOD for the N-RoSy relaxation when found" ON)
set(TENSORSCOPE_CHOLMOD_FOUND OFF)
if (TENSORSCOPE_USE_CHOLMOD)
  find_path(TENSORSCOPE_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(TENSORSCOPE_CHOLMOD_LIBRARY cholmod)
  mark_as_advanced(TENSORSCOPE_CHOLMOD_INCLUDE_DIR TENSORSCOPE_CHOLMOD_LIBRARY)
  if (TENSORSCOPE_CHOLMOD_INCLUDE_DIR AND TENSORSCOPE_CHOLMOD_LIBRARY)
    set(TENSORSCOPE_CHOLMOD_FOUND ON)
    message(STATUS "TensorScope: CHOLMOD ${TENSORSCOPE_CHOLMOD_LIBRARY} (N-RoSy relaxation)")
  else ()
    message(STATUS "TensorScope: CHOLMOD not found (libsuitesparse-dev): the N-RoSy relaxation uses Eigen's SimplicialLDLT")
  endif ()
endif ()

# Adds CHOLMOD to the interface of @p target (INTERFACE or PUBLIC usage).
function (tensorscope_use_cholmod target scope)
  if (TENSORSCOPE_CHOLMOD_FOUND)
    target_compile_definitions("${target}" ${scope} TENSORSCOPE_HAS_CHOLMOD=1)
    target_include_directories("${target}" ${scope} "${TENSORSCOPE_CHOLMOD_INCLUDE_DIR}")
    target_link_libraries("${target}" ${scope} "${TENSORSCOPE_CHOLMOD_LIBRARY}")
  endif ()
endfunction ()
