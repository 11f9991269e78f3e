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

# One ctest per quick committed report (scripts/report-studies.txt): regenerate it on 2 threads
# into the build tree and compare with reports/<name>. The slow ones: scripts/check-reports.sh.
set(study_list ${PROJECT_SOURCE_DIR}/scripts/report-studies.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${study_list})
file(STRINGS ${study_list} study_lines REGEX "^[a-z0-9-]+[ \t]+quick")
foreach(line IN LISTS study_lines)
  string(REGEX MATCH "^[a-z0-9-]+" study "${line}")
  add_test(NAME reports.${study}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-reports.sh --no-build
                   --build-dir ${PROJECT_BINARY_DIR} --threads 2
                   --out ${PROJECT_BINARY_DIR}/test-output/reports-check ${study})
  set_tests_properties(reports.${study} PROPERTIES LABELS reports TIMEOUT 600)
endforeach()
