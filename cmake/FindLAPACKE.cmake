# FindLAPACKE: LAPACK's C interface (Debian's liblapacke-dev ships no CMake package).
# Defines the imported target LAPACKE::LAPACKE (liblapacke, its header, LAPACK::LAPACK) and
# LAPACKE_LIBRARY / LAPACKE_INCLUDE_DIR. Used by the build and, installed next to
# tumbledockConfig.cmake, by the package's users: an imported target instead of a raw library
# path, so that the exported link interface of tumbledock::riccati names no build-machine path.
find_library(LAPACKE_LIBRARY NAMES lapacke)
find_path(LAPACKE_INCLUDE_DIR lapacke.h)
if(NOT TARGET LAPACK::LAPACK)
  find_package(LAPACK QUIET)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LAPACKE
  REQUIRED_VARS LAPACKE_LIBRARY LAPACKE_INCLUDE_DIR LAPACK_FOUND)
if(LAPACKE_FOUND AND NOT TARGET LAPACKE::LAPACKE)
  add_library(LAPACKE::LAPACKE UNKNOWN IMPORTED)
  set_target_properties(LAPACKE::LAPACKE PROPERTIES
    IMPORTED_LOCATION "${LAPACKE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LAPACKE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES LAPACK::LAPACK)
endif()
mark_as_advanced(LAPACKE_LIBRARY LAPACKE_INCLUDE_DIR)
