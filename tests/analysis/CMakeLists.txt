# Campaigns: samplers and statistics, the engine with a synthetic case, and the executable.
tumbledock_add_test(analysis_sampling_test SOURCES sampling_test.cpp DEPS tumbledock::analysis)
tumbledock_add_test(analysis_campaign_engine_test SOURCES campaign_engine_test.cpp
  DEPS tumbledock::analysis)
tumbledock_add_test(analysis_campaign_cli_test SOURCES campaign_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(analysis_campaign_cli_test tumbledock)
tumbledock_add_test(analysis_campaign_diagnosis_test SOURCES campaign_diagnosis_test.cpp
  DEPS tumbledock::analysis tumbledock::test_support)
# The probabilistic kinds' OpenTURNS core against closed forms (analytic limit states, Ishigami).
tumbledock_add_test(analysis_reliability_test SOURCES reliability_test.cpp DEPS tumbledock::analysis)
tumbledock_add_test(analysis_sensitivity_test SOURCES sensitivity_test.cpp DEPS tumbledock::analysis)
