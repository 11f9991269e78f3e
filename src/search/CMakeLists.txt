# search: NLopt worst-case search over an uncertain set, the R design (min–max) and the wheel
# sizing (issue 5); its settings (search_settings.h) are plain structs study/ binds to JSON.
tumbledock_add_library(search
  SOURCES search_settings.cpp optimiser.cpp optimiser_nlopt.cpp optimiser_screening.cpp
          optimiser_polish.cpp optimiser_random_comparison.cpp optimiser_codec.cpp evaluation_cache.cpp worst_case.cpp principal_spin.cpp
          worst_case_check.cpp design.cpp sizing.cpp
  DEPS tumbledock::analysis tumbledock::engine tumbledock::scenario nlohmann_json::nlohmann_json
  PRIVATE_DEPS NLopt::nlopt)
