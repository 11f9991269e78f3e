# Warnings and sanitizer flags applied per target, never globally.
function(tumbledock_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    # GCC 12 reports false positives inside Eigen's fixed-size expressions.
    -Wno-maybe-uninitialized)
  if(TUMBLEDOCK_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# tumbledock_add_library(name SOURCES ... DEPS ...): library tumbledock_<name>, alias tumbledock::<name>.
function(tumbledock_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tumbledock_${name} ${ARG_SOURCES})
  add_library(tumbledock::${name} ALIAS tumbledock_${name})
  target_include_directories(tumbledock_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(tumbledock_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  tumbledock_target_defaults(tumbledock_${name})
endfunction()

# tumbledock_add_test(name SOURCES ... DEPS ...): one GoogleTest executable registered with ctest.
function(tumbledock_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  tumbledock_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE
    TUMBLEDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TUMBLEDOCK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
