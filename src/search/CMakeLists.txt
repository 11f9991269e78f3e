# search: NLopt worst-case search over an uncertain set, the R design (min–max) and the wheel
# sizing (issue 5). Above study/ (it maps points onto studies' simulation specs), below cli/.
tumbledock_add_library(search
  SOURCES optimiser.cpp worst_case.cpp principal_spin.cpp worst_case_check.cpp design.cpp sizing.cpp
  DEPS tumbledock::study tumbledock::analysis tumbledock::sim nlohmann_json::nlohmann_json
  PRIVATE_DEPS NLopt::nlopt OpenMP::OpenMP_CXX)
