# The test-support library: the nominal case, reproducible random states, oracles of the
# controller, study builders and shared tolerances. Headers as "support/<name>.h", namespace
# tumbledock::test_support. Not part of the installed package (tumbledock_add_library skips
# folders outside src/).
tumbledock_add_library(test_support
  SOURCES nominal_case.cpp controller_oracles.cpp studies.cpp
  DEPS tumbledock::study nlohmann_json::nlohmann_json)
target_include_directories(tumbledock_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
