# The application layer in process: the feasibility composition of typed part outcomes (runs
# small simulations; no browser, no executable).
tumbledock_add_test(app_feasibility_composition_test SOURCES feasibility_composition_test.cpp
  DEPS tumbledock::app tumbledock::test_support)
# The estimate printed before a run, against the committed reports' simulation counts.
tumbledock_add_test(app_run_estimate_test SOURCES run_estimate_test.cpp
  DEPS tumbledock::app tumbledock::schema)
