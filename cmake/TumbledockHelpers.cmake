# Warnings and sanitizer flags applied per target, never globally.
function(tumbledock_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    # GCC 12 reports false positives inside Eigen's fixed-size expressions (clang has no such
    # option and would warn about it on every file).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  # -fno-sanitize-recover=all: a UBSan finding stops the program (exit ≠ 0) instead of printing
  # and going on, so that scripts/sanitize.sh and the fuzzers fail on it.
  if(TUMBLEDOCK_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  # The fuzz build (fuzz/CMakeLists.txt): the code a harness reaches carries libFuzzer's coverage
  # instrumentation; only the harness executables link libFuzzer itself (-fsanitize=fuzzer).
  if(TUMBLEDOCK_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

include(GNUInstallDirs)
# The installed package (cmake/TumbledockPackage.cmake): headers under include/tumbledock, as the
# sources include them ("sim/simulation.h"); libraries in the export set tumbledockTargets.
set(TUMBLEDOCK_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/tumbledock)

# tumbledock_add_library(name SOURCES ... DEPS ...): library tumbledock_<name>, alias tumbledock::<name>.
# The library is installed and exported as tumbledock::<name> with nothing more to write: its
# folder's headers (every *.h of the calling folder, installed once per folder), and the headers
# of its include directories inside the build tree (configure_file or build-time generated), at
# their path relative to that directory.
function(tumbledock_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tumbledock_${name} ${ARG_SOURCES})
  add_library(tumbledock::${name} ALIAS tumbledock_${name})
  target_include_directories(tumbledock_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${TUMBLEDOCK_INSTALL_INCLUDEDIR}>)
  # The headers are C++20: a user of the installed package compiles them as such.
  target_compile_features(tumbledock_${name} PUBLIC cxx_std_20)
  target_link_libraries(tumbledock_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  tumbledock_target_defaults(tumbledock_${name})
  tumbledock_reuse_pch(tumbledock_${name} tumbledock_pch ${ARG_DEPS} ${ARG_PRIVATE_DEPS})
  # A library outside src/ (test support) is not part of the package.
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder STREQUAL "" OR folder MATCHES "^\\.\\.")
    return()
  endif()
  tumbledock_install_library(tumbledock_${name} ${name})
  tumbledock_install_folder_headers(${folder})
  # Generated include directories are usually added after this call (they name the target):
  # look at them when the folder's CMakeLists.txt is done.
  cmake_language(EVAL CODE
    "cmake_language(DEFER CALL tumbledock_install_generated_headers [[tumbledock_${name}]])")
endfunction()

# tumbledock_install_library(target export_name): into lib/ and the export set, as tumbledock::<export_name>.
function(tumbledock_install_library target export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT tumbledockTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# The *.h of the calling folder except its *_internal.h into include/tumbledock/<folder> (its path
# below src/). Globbed for install only (the build lists its sources); CONFIGURE_DEPENDS notices a
# header added or removed.
function(tumbledock_install_folder_headers folder)
  get_property(done DIRECTORY PROPERTY TUMBLEDOCK_HEADERS_INSTALLED)
  if(done)
    return()
  endif()
  set_property(DIRECTORY PROPERTY TUMBLEDOCK_HEADERS_INSTALLED TRUE)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  # A folder's *_internal.h is shared by its own sources only (riccati/care_internal.h,
  # search/optimiser_internal.h): not part of the package.
  list(FILTER headers EXCLUDE REGEX "_internal\\.h$")
  install(FILES ${headers} DESTINATION ${TUMBLEDOCK_INSTALL_INCLUDEDIR}/${folder})
endfunction()

# The headers under the target's include directories that lie in the build tree (such as
# build/src/report/generated for "report/build_info.h"), each directory once.
function(tumbledock_install_generated_headers target)
  get_target_property(dirs ${target} INCLUDE_DIRECTORIES)
  get_target_property(interface_dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir IN LISTS dirs interface_dirs)
    string(REGEX REPLACE "^\\$<BUILD_INTERFACE:(.*)>$" "\\1" dir "${dir}")
    if(dir MATCHES "\\$<" OR NOT IS_ABSOLUTE "${dir}")
      continue()
    endif()
    cmake_path(IS_PREFIX PROJECT_BINARY_DIR "${dir}" NORMALIZE in_build_tree)
    get_property(done GLOBAL PROPERTY TUMBLEDOCK_GENERATED_INSTALLED)
    if(in_build_tree AND NOT dir IN_LIST done)
      set_property(GLOBAL APPEND PROPERTY TUMBLEDOCK_GENERATED_INSTALLED "${dir}")
      install(DIRECTORY ${dir}/ DESTINATION ${TUMBLEDOCK_INSTALL_INCLUDEDIR}
        OPTIONAL FILES_MATCHING PATTERN "*.h" PATTERN CMakeFiles EXCLUDE)
    endif()
  endforeach()
endfunction()

# tumbledock_add_test(name SOURCES ... DEPS ...): GoogleTest sources whose TESTs are registered
# with ctest under their own names (Suite.Name). name is an OBJECT library: its sources compile
# with exactly its own DEPS, definitions and options (target_compile_definitions(name ...),
# add_dependencies(name ...) and target_link_libraries(name ...) work on it as on the executable it
# used to be). The test sources of one folder link into one executable, <folder>_tests
# (tumbledock_link_folder_tests, run at the end of the folder): one link and one gtest_main per
# folder instead of one per source.
function(tumbledock_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} OBJECT ${ARG_SOURCES})
  # Compiled as executable code (-fPIE, as before the merge), not as library code (-fPIC).
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  target_compile_options(${name} PRIVATE ${CMAKE_CXX_COMPILE_OPTIONS_PIE})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest)
  tumbledock_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE
    TUMBLEDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TUMBLEDOCK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  tumbledock_reuse_pch(${name} tumbledock_test_pch ${ARG_DEPS})
  get_property(parts DIRECTORY PROPERTY TUMBLEDOCK_TEST_PARTS)
  if(NOT parts)
    cmake_language(DEFER CALL tumbledock_link_folder_tests)
  endif()
  set_property(DIRECTORY APPEND PROPERTY TUMBLEDOCK_TEST_PARTS ${name})
endfunction()

# The executable <folder>_tests of the calling folder's tumbledock_add_test parts, with gtest_main;
# gtest_discover_tests makes each TEST a ctest test.
function(tumbledock_link_folder_tests)
  get_property(parts DIRECTORY PROPERTY TUMBLEDOCK_TEST_PARTS)
  cmake_path(GET CMAKE_CURRENT_SOURCE_DIR FILENAME folder)
  set(exe ${folder}_tests)
  add_executable(${exe})
  target_link_libraries(${exe} PRIVATE ${parts} GTest::gtest_main)
  tumbledock_target_defaults(${exe})
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
