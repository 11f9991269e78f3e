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
# The libFuzzer harnesses of fuzz/ (scripts/fuzz.sh, docs/ci.md); clang only.
option(TUMBLEDOCK_FUZZ "Build the libFuzzer harnesses (clang), the libraries instrumented" OFF)
if(TUMBLEDOCK_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TUMBLEDOCK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(TUMBLEDOCK_FUZZ AND TUMBLEDOCK_SANITIZE)
  message(FATAL_ERROR "TUMBLEDOCK_FUZZ already builds with ASan and UBSan: drop TUMBLEDOCK_SANITIZE")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TumbledockHelpers)
include(TumbledockDependencies)
# One precompiled header for the libraries, one for the tests (the module says why and how).
include(TumbledockPrecompiledHeaders)

# The layers of src/, lowest first (docs/architecture.md). A folder may include and link only
# folders before it in this list; tests/architecture checks every #include against it.
set(TUMBLEDOCK_LAYERS
  core math riccati dynamics control sim
  scenario engine
  analysis search boundary feasibility
  schema study report tabular app cli)
foreach(layer IN LISTS TUMBLEDOCK_LAYERS)
  add_subdirectory(src/${layer})
endforeach()

# The Python package (python/: pybind11), when pybind11, Python's headers and numpy are found.
add_subdirectory(python)

# The fuzz harnesses' entry functions (and, with TUMBLEDOCK_FUZZ, the harnesses and their ctest).
if(TUMBLEDOCK_BUILD_TESTS OR TUMBLEDOCK_FUZZ)
  enable_testing()
endif()
add_subdirectory(fuzz)

if(TUMBLEDOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TUMBLEDOCK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The installable, exported package (find_package(tumbledock)): cmake/TumbledockPackage.cmake.
include(TumbledockPackage)
