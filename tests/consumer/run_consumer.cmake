# install_consumer_test (tests/CMakeLists.txt): installs the build tree into a fresh prefix,
# configures and builds tests/consumer against it alone, and runs the consumer.
#   cmake -DBUILD_DIR=<tumbledock build> -DWORK_DIR=<scratch> -DCONSUMER_DIR=<tests/consumer>
#         [-DGENERATOR=...] [-DBUILD_TYPE=...] [-DCXX_COMPILER=...] [-DCXX_COMPILER_LAUNCHER=...]
#         [-DLINKER_FLAGS=...] -P run_consumer.cmake
# Needs a complete build (ctest runs after `cmake --build`, as scripts/test.sh does): the install
# fails on any library that was not built.
foreach(var BUILD_DIR WORK_DIR CONSUMER_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "run_consumer.cmake: ${var} is not set")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run what)
  string(TIMESTAMP start "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  string(TIMESTAMP end "%s")
  math(EXPR seconds "${end} - ${start}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "install_consumer_test: ${what} failed (${status})")
  endif()
  message(STATUS "install_consumer_test: ${what}: ${seconds} s")
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
list(LENGTH installed n_installed)
message(STATUS "installed ${n_installed} files into ${prefix}")

set(options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(GENERATOR)
  list(APPEND options -G ${GENERATOR})
endif()
foreach(pair "BUILD_TYPE;CMAKE_BUILD_TYPE" "CXX_COMPILER;CMAKE_CXX_COMPILER"
             "CXX_COMPILER_LAUNCHER;CMAKE_CXX_COMPILER_LAUNCHER" "LINKER_FLAGS;CMAKE_EXE_LINKER_FLAGS")
  list(GET pair 0 from)
  list(GET pair 1 to)
  if(${from})
    list(APPEND options "-D${to}=${${from}}")
  endif()
endforeach()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${build} ${options})
# The package must come from the fresh prefix, not from anything else on the machine.
file(STRINGS ${build}/CMakeCache.txt found REGEX "^tumbledock_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found "${found}")
cmake_path(IS_PREFIX prefix "${found}" NORMALIZE from_prefix)
if(NOT from_prefix)
  message(FATAL_ERROR "install_consumer_test: tumbledock found in ${found}, not in ${prefix}")
endif()
run("building the consumer" ${CMAKE_COMMAND} --build ${build})
run("the consumer's run" ${build}/tumbledock_consumer)
run("the whole-package consumer" ${build}/tumbledock_consumer_all)
