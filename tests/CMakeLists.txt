# One folder per src/ layer; each adds its own test executables with tumbledock_add_test.
# support/ first: the shared test-support library (tumbledock::test_support) they link.
add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(math)
add_subdirectory(riccati)
add_subdirectory(dynamics)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(study)
add_subdirectory(cli)
add_subdirectory(analysis)
add_subdirectory(feasibility)
add_subdirectory(report)
add_subdirectory(schemas)
add_subdirectory(boundary)
add_subdirectory(search)
add_subdirectory(app)
add_subdirectory(reports)
add_subdirectory(architecture)
add_subdirectory(fuzz)
add_subdirectory(tabular)
add_subdirectory(python)

# The installed package used by a standalone project (tests/consumer): install into a scratch
# prefix, configure, build and run the consumer. Runs after the build, like every test here.
add_test(NAME install_consumer_test
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DGENERATOR=${CMAKE_GENERATOR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
          "-DLINKER_FLAGS=$<$<BOOL:${TUMBLEDOCK_SANITIZE}>:-fsanitize=address,undefined>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_consumer_test PROPERTIES TIMEOUT 900)
