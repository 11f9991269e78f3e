# The feasibility study's settings, body of evidence (read back from its parts' outputs),
# requirement table, wheel recommendation and its verification, quality gates and verdict.
tumbledock_add_library(feasibility
  SOURCES evidence.cpp requirements.cpp requirement_table.cpp wheel_recommendation.cpp
          wheel_verification.cpp quality.cpp
  DEPS tumbledock::scenario tumbledock::core nlohmann_json::nlohmann_json)
