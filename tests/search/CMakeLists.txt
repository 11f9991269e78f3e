tumbledock_add_test(search_optimiser_test SOURCES optimiser_test.cpp DEPS tumbledock::search tumbledock::study)
# The restart journal's line reader (no simulation runs).
tumbledock_add_test(search_evaluation_cache_test SOURCES evaluation_cache_test.cpp DEPS tumbledock::search)
tumbledock_add_test(search_worst_case_test SOURCES worst_case_test.cpp DEPS tumbledock::search tumbledock::study tumbledock::test_support)
tumbledock_add_test(search_principal_spin_test SOURCES principal_spin_test.cpp DEPS tumbledock::search tumbledock::study)
tumbledock_add_test(search_design_test SOURCES design_test.cpp DEPS tumbledock::search tumbledock::study tumbledock::test_support)
# The evaluation ceiling the run estimate prints, against searches on an analytic objective.
tumbledock_add_test(search_evaluation_ceiling_test SOURCES evaluation_ceiling_test.cpp DEPS tumbledock::search)
