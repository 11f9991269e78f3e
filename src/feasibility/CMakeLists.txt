# The feasibility study's body of evidence (read back from its parts' outputs), requirement
# table, wheel recommendation and its verification, quality gates and verdict. The parts are
# composed by the cli, which runs the other study kinds.
tumbledock_add_library(feasibility
  SOURCES evidence.cpp requirements.cpp requirement_table.cpp wheel_recommendation.cpp
          wheel_verification.cpp quality.cpp
  DEPS tumbledock::core tumbledock::study nlohmann_json::nlohmann_json)
