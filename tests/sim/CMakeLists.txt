tumbledock_add_test(sim_closed_loop_test SOURCES closed_loop_test.cpp DEPS tumbledock::study)
