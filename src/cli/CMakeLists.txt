tumbledock_add_library(cli
  SOURCES run_command.cpp report_command.cpp feasibility_command.cpp feasibility_parts.cpp boundary_command.cpp search_commands.cpp
  DEPS tumbledock::report tumbledock::study tumbledock::feasibility tumbledock::boundary_study tumbledock::search)
target_compile_definitions(tumbledock_cli PRIVATE TUMBLEDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tumbledock main.cpp)
target_link_libraries(tumbledock PRIVATE tumbledock::cli CLI11::CLI11)
tumbledock_target_defaults(tumbledock)
# The executable sits at the top of the build tree: build/tumbledock.
set_target_properties(tumbledock PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
