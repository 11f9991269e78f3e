# The feasibility study's settings, body of evidence (from its parts' typed outcomes),
# requirement table, wheel recommendation and its verification, quality gates, probability of
# success, remedies, verdict (and its sentence) and outcome.
tumbledock_add_library(feasibility
  SOURCES evidence.cpp requirements.cpp requirement_table.cpp wheel_recommendation.cpp
          wheel_verification.cpp quality.cpp part_quality.cpp success_probability.cpp
          boundary_summary.cpp mission_range.cpp remedies.cpp verdict_sentence.cpp
          feasibility_outcome.cpp
  DEPS tumbledock::boundary tumbledock::search tumbledock::analysis tumbledock::scenario
       tumbledock::core nlohmann_json::nlohmann_json)
