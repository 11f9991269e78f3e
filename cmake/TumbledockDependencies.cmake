# Every dependency comes from a Debian 12 package (scripts/install-deps.sh).
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(NLopt CONFIG REQUIRED)
find_package(Ceres CONFIG REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(valijson CONFIG REQUIRED)
find_package(Boost 1.74 CONFIG REQUIRED)
find_package(LAPACK REQUIRED)
# LAPACKE and Random123 have no CMake package: cmake/FindLAPACKE.cmake, cmake/FindRandom123.cmake.
find_package(LAPACKE MODULE REQUIRED)
find_package(Random123 MODULE REQUIRED)
# OpenTURNS (libopenturns-dev) exports a plain target OT; analysis/ links it as tumbledock::openturns.
find_package(OpenTURNS CONFIG REQUIRED)
# The engine's MPI backend (engine/ranks.h; Open MPI from libopenmpi-dev): on when MPI is found.
find_package(MPI COMPONENTS CXX QUIET)
option(TUMBLEDOCK_MPI "Build the MPI backend of the evaluation engine" ${MPI_CXX_FOUND})
if(TUMBLEDOCK_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
endif()
# The HDF5 export (tabular/, libhdf5-dev): on when HDF5's C library is found; without it the
# export writes CSV only and says so.
# AUTO, as TUMBLEDOCK_PYTHON (python/CMakeLists.txt): found later, used at the next configure.
find_package(HDF5 COMPONENTS C QUIET)
set(TUMBLEDOCK_HDF5 AUTO CACHE STRING "The HDF5 export: AUTO (when found), ON, OFF")
if(TUMBLEDOCK_HDF5 AND (HDF5_FOUND OR NOT TUMBLEDOCK_HDF5 STREQUAL "AUTO"))
  find_package(HDF5 COMPONENTS C REQUIRED)
  set(TUMBLEDOCK_WITH_HDF5 ON)
else()
  set(TUMBLEDOCK_WITH_HDF5 OFF)
  message(STATUS "HDF5 export: off (libhdf5-dev not found, or TUMBLEDOCK_HDF5=OFF): "
                 "tumbledock export writes CSV only")
endif()
if(TUMBLEDOCK_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  # SLICOT is only a test oracle (static Fortran library).
  find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
  enable_language(Fortran)
endif()
if(TUMBLEDOCK_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()

# The libraries link these two through tumbledock::lapacke and tumbledock::random123, which are
# exported with them (cmake/tumbledockConfig.cmake.in finds the packages again for the users).
add_library(tumbledock_lapacke INTERFACE)
target_link_libraries(tumbledock_lapacke INTERFACE LAPACKE::LAPACKE)
add_library(tumbledock::lapacke ALIAS tumbledock_lapacke)

add_library(tumbledock_random123 INTERFACE)
target_link_libraries(tumbledock_random123 INTERFACE Random123::Random123)
add_library(tumbledock::random123 ALIAS tumbledock_random123)

add_library(tumbledock_openturns INTERFACE)
target_link_libraries(tumbledock_openturns INTERFACE OT)
add_library(tumbledock::openturns ALIAS tumbledock_openturns)
