# The report regression check: report_compare compares a committed report folder with a
# regenerated one (report_compare.h); scripts/check-reports.sh regenerates and compares.
add_library(tumbledock_report_compare STATIC report_compare.cpp)
target_include_directories(tumbledock_report_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumbledock_report_compare PUBLIC nlohmann_json::nlohmann_json)
tumbledock_target_defaults(tumbledock_report_compare)

add_executable(report_compare report_compare_main.cpp)
target_link_libraries(report_compare PRIVATE tumbledock_report_compare)
tumbledock_target_defaults(report_compare)
# Beside build/tumbledock, where scripts/check-reports.sh looks for both.
set_target_properties(report_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

tumbledock_add_test(report_compare_test SOURCES report_compare_test.cpp DEPS tumbledock_report_compare)

