# Eigen's general eigensolver as a test oracle, instantiated once for the sizes the tests use
# (support/eigen_oracles.h): Eigen only, so that the riccati tests can link it without waiting
# for the libraries test_support needs.
tumbledock_add_library(test_eigen_oracles
  SOURCES eigen_oracles.cpp eigen_oracles_sdre.cpp
  DEPS Eigen3::Eigen)
target_include_directories(tumbledock_test_eigen_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The test-support library: the nominal case, reproducible random states, oracles of the
# controller, study builders and shared tolerances. Headers as "support/<name>.h", namespace
# tumbledock::test_support. Not part of the installed package (tumbledock_add_library skips
# folders outside src/).
tumbledock_add_library(test_support
  SOURCES nominal_case.cpp controller_oracles.cpp studies.cpp
  DEPS tumbledock::study nlohmann_json::nlohmann_json)
target_include_directories(tumbledock_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumbledock_test_support PUBLIC tumbledock_test_eigen_oracles)
