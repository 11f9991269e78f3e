cmake_minimum_required(VERSION 3.25)
project(tumbledock VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUMBLEDOCK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TUMBLEDOCK_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TUMBLEDOCK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TumbledockHelpers)
include(TumbledockDependencies)

# Lowest layer first: a folder may only link folders above it in this list.
add_subdirectory(src/core)
add_subdirectory(src/math)
add_subdirectory(src/riccati)
add_subdirectory(src/dynamics)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/analysis)
add_subdirectory(src/boundary)
add_subdirectory(src/study)
add_subdirectory(src/search)
add_subdirectory(src/report)
add_subdirectory(src/feasibility)
add_subdirectory(src/cli)

if(TUMBLEDOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TUMBLEDOCK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The installable, exported package (find_package(tumbledock)): cmake/TumbledockPackage.cmake.
include(TumbledockPackage)
