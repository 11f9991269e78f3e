# Precompiled headers (issue 13). Parsing the standard library, Eigen, nlohmann/json and gtest is
# about half of the compile time of a typical translation unit; a precompiled header does it once.
# Two PCHs, each built once and reused by every target of its kind (REUSE_FROM):
#   tumbledock_pch       the libraries of tumbledock_add_library (-fPIC, like them)
#   tumbledock_test_pch  the test sources of tumbledock_add_test (-fPIE, like them; with gtest)
# The PCH targets have no definitions and no options of their own beyond those every consumer
# has, so that GCC accepts them: GCC refuses a PCH built with a different -fpic/-fpie, language
# standard or value of any macro the headers test (NDEBUG, _OPENMP, EIGEN_*, JSON_*, ...), and
# then compiles the headers as text (CMake adds -Winvalid-pch: a warning says so). Either way a
# consumer's code is what it was: the same flags, and these headers included before its own.
# A target whose sources compile with -fopenmp (OpenMP::OpenMP_CXX among its DEPS) would refuse
# the PCH (_OPENMP), so it gets none.
option(TUMBLEDOCK_PRECOMPILE_HEADERS "Reuse one precompiled header per kind of target" ON)

set(TUMBLEDOCK_PCH_HEADERS
  <algorithm> <array> <chrono> <cmath> <cstddef> <cstdint> <cstdio> <cstdlib> <filesystem>
  <fstream> <functional> <limits> <map> <memory> <optional> <set> <sstream> <stdexcept> <string>
  <utility> <vector>
  <Eigen/Dense> <nlohmann/json.hpp>)

# An OBJECT library that only compiles its precompiled header (and an empty source).
function(tumbledock_add_pch_target target)
  cmake_parse_arguments(ARG "" "" "HEADERS;DEPS" ${ARGN})
  set(anchor ${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp)
  file(CONFIGURE OUTPUT ${anchor}
    CONTENT "// The translation unit that carries ${target}'s precompiled header.\n")
  add_library(${target} OBJECT ${anchor})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  tumbledock_target_defaults(${target})
  target_precompile_headers(${target} PRIVATE ${ARG_HEADERS})
endfunction()

if(TUMBLEDOCK_PRECOMPILE_HEADERS)
  tumbledock_add_pch_target(tumbledock_pch
    HEADERS ${TUMBLEDOCK_PCH_HEADERS}
    DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
  if(TUMBLEDOCK_BUILD_TESTS)
    tumbledock_add_pch_target(tumbledock_test_pch
      HEADERS ${TUMBLEDOCK_PCH_HEADERS} <gtest/gtest.h>
      DEPS Eigen3::Eigen nlohmann_json::nlohmann_json GTest::gtest)
    set_target_properties(tumbledock_test_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    target_compile_options(tumbledock_test_pch PRIVATE ${CMAKE_CXX_COMPILE_OPTIONS_PIE})
  endif()
endif()

# tumbledock_reuse_pch(target pch DEPS...): target compiles with pch, unless PCHs are off or its
# DEPS bring -fopenmp.
function(tumbledock_reuse_pch target pch)
  if(NOT TARGET ${pch} OR "OpenMP::OpenMP_CXX" IN_LIST ARGN)
    return()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${pch})
endfunction()
