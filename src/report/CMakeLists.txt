# Build facts for every report's provenance (no -ffast-math, no -march=native: results must not
# depend on the CPU).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
set(TUMBLEDOCK_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type_upper}}")
string(STRIP "${TUMBLEDOCK_BUILD_FLAGS}" TUMBLEDOCK_BUILD_FLAGS)
configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report/build_info.h @ONLY)
# The commit of every report's provenance, read at each build (cmake/GitCommit.cmake says why).
add_custom_target(tumbledock_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/report/git_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/report/git_commit.h
  COMMENT "Reading the git commit for the reports' provenance")

tumbledock_add_library(report
  SOURCES provenance.cpp report_writer.cpp simulation_output.cpp campaign_output.cpp gnuplot.cpp
    html_report.cpp html_text.cpp html_sections.cpp html_feasibility.cpp html_figures.cpp boundary_output.cpp
    boundary_figures.cpp boundary_report.cpp boundary_check_output.cpp search_output.cpp
    feasibility_output.cpp feasibility_part_summary.cpp controller_weights_output.cpp
    probabilistic_output.cpp
  DEPS tumbledock::schema tumbledock::study tumbledock::feasibility tumbledock::boundary tumbledock::search
       tumbledock::analysis nlohmann_json::nlohmann_json)
target_include_directories(tumbledock_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(tumbledock_report tumbledock_git_commit)
