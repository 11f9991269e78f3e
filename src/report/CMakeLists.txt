# Build facts for every report's provenance (no -ffast-math, no -march=native: results must not
# depend on the CPU).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
set(TUMBLEDOCK_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type_upper}}")
string(STRIP "${TUMBLEDOCK_BUILD_FLAGS}" TUMBLEDOCK_BUILD_FLAGS)
configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report/build_info.h @ONLY)

tumbledock_add_library(report
  SOURCES provenance.cpp report_writer.cpp simulation_output.cpp campaign_output.cpp gnuplot.cpp
    html_report.cpp
  DEPS tumbledock::study tumbledock::analysis tumbledock::sim nlohmann_json::nlohmann_json)
target_include_directories(tumbledock_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
