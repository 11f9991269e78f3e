tumbledock_add_test(sim_closed_loop_test SOURCES closed_loop_test.cpp DEPS tumbledock::study tumbledock::test_support)
tumbledock_add_test(sim_wheel_momentum_events_test SOURCES wheel_momentum_events_test.cpp DEPS tumbledock::study tumbledock::test_support)
tumbledock_add_test(sim_capture_test SOURCES capture_test.cpp DEPS tumbledock::sim tumbledock::test_support)
tumbledock_add_test(sim_control_law_test SOURCES control_law_test.cpp DEPS tumbledock::scenario tumbledock::test_support)
