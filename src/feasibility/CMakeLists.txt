# The requirement table and verdict of a feasibility study (pure logic; the parts are composed
# by the cli, which runs the other study kinds).
tumbledock_add_library(feasibility
  SOURCES requirements.cpp
  DEPS tumbledock::core nlohmann_json::nlohmann_json)
