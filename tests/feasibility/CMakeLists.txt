# The feasibility requirement table and verdict rules, the body of evidence, the wheel
# recommendation and the quality gates (no simulation).
tumbledock_add_test(feasibility_requirements_test SOURCES requirements_test.cpp
  DEPS tumbledock::feasibility tumbledock::study)
tumbledock_add_test(feasibility_evidence_test SOURCES evidence_test.cpp
  DEPS tumbledock::feasibility tumbledock::study tumbledock::test_support)
# Properties of the composed report on small random studies, run through the executable.
tumbledock_add_test(feasibility_property_test SOURCES feasibility_property_test.cpp
  DEPS nlohmann_json::nlohmann_json tumbledock::test_support)
add_dependencies(feasibility_property_test tumbledock)
# Why non-capturing evidence did not capture, aggregated (real nominal runs, ≈ 0.3 s).
tumbledock_add_test(feasibility_diagnosis_aggregation_test SOURCES diagnosis_aggregation_test.cpp
  DEPS tumbledock::feasibility tumbledock::test_support)
# Probability of success, the remedies table and the verdict sentence (no simulation).
tumbledock_add_test(feasibility_success_probability_test SOURCES success_probability_test.cpp
  DEPS tumbledock::feasibility)
tumbledock_add_test(feasibility_remedies_test SOURCES remedies_test.cpp DEPS tumbledock::feasibility)
