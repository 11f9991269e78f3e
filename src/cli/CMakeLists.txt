# cli: flags → app options and exit codes; the only place CLI11 appears.
add_executable(tumbledock main.cpp)
target_link_libraries(tumbledock PRIVATE tumbledock::app CLI11::CLI11)
tumbledock_target_defaults(tumbledock)
# The executable sits at the top of the build tree: build/tumbledock.
set_target_properties(tumbledock PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
